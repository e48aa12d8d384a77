//! Enums of named options (a vehicle kind, an irregularity kind, a
//! spectrum): every option in the order shown to users, the name a preset
//! spells it with, and the parse of that name, written once.

/// Gives `$ty` an `ALL` array of its options in the order listed, `name()`
/// (the preset spelling) and `parse()` (its inverse, exact match).
macro_rules! named_options {
    ($ty:ident { $($variant:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every option, in the order shown to users.
            pub const ALL: [$ty; [$($name),+].len()] = [$($ty::$variant),+];

            /// The name used in presets.
            pub fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name),+
                }
            }

            /// Parse a preset name.
            pub fn parse(text: &str) -> Option<$ty> {
                $ty::ALL.into_iter().find(|k| k.name() == text)
            }
        }
    };
}
pub(crate) use named_options;

#[cfg(test)]
mod tests {
    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Colour {
        Red,
        DeepBlue,
    }
    named_options!(Colour { Red => "red", DeepBlue => "deep-blue" });

    #[test]
    fn every_name_parses_back_and_others_are_refused() {
        assert_eq!(Colour::ALL, [Colour::Red, Colour::DeepBlue]);
        for c in Colour::ALL {
            assert_eq!(Colour::parse(c.name()), Some(c));
        }
        assert_eq!(Colour::parse("Red"), None);
        assert_eq!(Colour::parse("deep"), None);
    }
}
