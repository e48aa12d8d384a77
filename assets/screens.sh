#!/bin/sh
# Regenerate the TUI guide's text screenshots: one frame per TUI tab at 100x30,
# drawn by the scripted headless mode of the release binary, and put them
# into docs/TUI.md (each ```text block after a
# line naming the shot, e.g. "<!-- screen: peaks -->").
#
#   sh assets/screens.sh          (from anywhere in the repository)
#
# Writes assets/screens/{parameters,modes,frequencies,response,peaks,foundation,demo}.txt.
set -eu
cd "$(dirname "$0")/.."
cargo build --release --quiet
bin=./target/release/railvib
out=assets/screens
mkdir -p "$out"
# A private, empty user-preset directory: the frames depend on nothing local.
config=$(mktemp -d)
trap 'rm -rf "$config"' EXIT
shot() {
    # $3: the subcommand and its options (split on spaces).
    # shellcheck disable=SC2086
    RAILVIB_CONFIG_DIR="$config" "$bin" $3 --headless --size 100x30 --keys "$2" >"$out/$1.txt"
    echo "wrote $out/$1.txt"
}
shot parameters "<wait>" tui
shot modes "2 <wait>" tui
shot frequencies "3 <wait>" tui
shot response "4 <wait>" tui
shot peaks "5 <wait>" tui
shot foundation "6 <wait>" "tui --preset uic60-eva-pad"
shot demo "<wait> <tick> <tick> <tick> <wait>" demo
# Splice each shot into docs/TUI.md after its marker.
python3 - "$out" <<'PY'
import re, sys, pathlib
out = pathlib.Path(sys.argv[1])
readme = pathlib.Path("docs/TUI.md")
text = readme.read_text()
for shot in ["parameters", "modes", "frequencies", "response", "peaks", "foundation", "demo"]:
    frame = (out / f"{shot}.txt").read_text().rstrip("\n")
    pattern = re.compile(r"(<!-- screen: %s -->\n```text\n)(.*?)(^```$)" % shot, re.S | re.M)
    text, n = pattern.subn(lambda m: m.group(1) + frame + "\n" + m.group(3), text)
    if n != 1:
        sys.exit(f"docs/TUI.md: no screen marker for {shot}")
readme.write_text(text)
print("docs/TUI.md updated")
PY
