#!/usr/bin/env bash
# The README's figures, made again by the program of a build:
#
#   bash assets/figures/make.sh [BUILD]        explorer.png, render-follow.png, sweep-soft.png
#   ALL=1 bash assets/figures/make.sh [BUILD]  and the coupled model's three (minutes)
#
# Each command is the one the document beside the figure shows. The explorer
# is captured with tmux at 120x40 after six seconds of simulated time and
# drawn by termshot.py (Pillow).
set -eu
top=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$top/build}" && pwd)
export PATH=$build/app:$PATH RAILWAVE_RENDER_MODULE=$build/render/railwave-render.so
out=$top/assets/figures
tmp=$(mktemp -d)
trap 'tmux -L railwave-figures kill-server 2>/dev/null; rm -rf "$tmp"' EXIT
cd "$tmp"

tmux -L railwave-figures new-session -d -s fig -x 120 -y 40 "railwave tui --track soft --speed 200"
sleep 6
tmux -L railwave-figures capture-pane -e -p -t fig >screen.txt
/usr/bin/python3 "$top/assets/figures/termshot.py" screen.txt "$out/explorer.png"

railwave render --track soft --vehicle C --speed 200 --frames 31 --camera follow \
	--size 1280x720 --out frames 2>/dev/null
cp frames/frame_00030.png "$out/render-follow.png"

railwave sweep --track soft --vehicles A,C,D,single --speeds 20:400:5 --png "$out/sweep-soft.png" >/dev/null

if [ -n "${ALL:-}" ]; then
	railwave run --model vehicle --vehicle D --speed 100 --wheel-flat 1:40 --distance 20 \
		--interval 2e-4 --png "$out/run-flat.png" >/dev/null
	railwave sweep --model vehicle --speeds 60:120:5 --wheel-harmonics "1:0.3,2:0.1,3:0.05" \
		--png "$out/sweep-wheel-harmonics.png" >/dev/null
	railwave sweep --model vehicle --speeds 60:120:5 --wheel-harmonics "1:0.3,2:0.1,3:0.05" \
		--track-class FRA6 --joints 25 --joint-dip 3 --png "$out/sweep-joints.png" >/dev/null
fi
