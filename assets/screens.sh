#!/bin/sh
# Regenerate the README's text screenshots: one frame per TUI tab at 100x30,
# drawn by the scripted headless mode of the release binary.
#
#   sh assets/screens.sh          (from anywhere in the repository)
#
# Writes assets/screens/{parameters,modes,frequencies,response,peaks}.txt.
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
    RAILVIB_CONFIG_DIR="$config" "$bin" tui --headless --size 100x30 --keys "$2" >"$out/$1.txt"
    echo "wrote $out/$1.txt"
}
shot parameters "<wait>"
shot modes "2 <wait>"
shot frequencies "3 <wait>"
shot response "4 <wait>"
shot peaks "5 <wait>"
