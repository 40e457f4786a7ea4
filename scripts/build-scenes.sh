#!/usr/bin/env bash
# The light modules of `make pkg`: each scene alone (`--no-default-features --features scene-ID`)
# into web/pkg-scenes/ID/ (ID.js, ID_bg.wasm, ID.d.ts), the modules the playground's pages load
# (web/lib/scene-modules.js); web/pkg, built before, is the whole JS API. A module newer than
# every source is kept (the second `make pkg` of `make test` takes a second). Prints each
# module's size, raw and gzip -9.
set -euo pipefail
cd "$(dirname "$0")/.."
# conventions-lab is not a scene: the Conventions page's lab and test-file export, on demand.
SCENES=(complex algebra axis-angle conventions slerp gimbal pros-cons calculator exercise benchmark hypersphere conventions-lab)
for id in "${SCENES[@]}"; do
	wasm="web/pkg-scenes/$id/${id}_bg.wasm"
	if [[ ! -f "$wasm" || -n "$(find crate kernels Cargo.toml Cargo.lock "$0" -newer "$wasm" -print -quit)" ]]; then
		# The calculator is built at opt-level "z" (4 kB gzipped smaller than "s"; it has no
		# hot loop, and the kernels' crate stays at opt-level 3); so are the exercises, which
		# read answers with the calculator. The other scenes stay at "s".
		level=s
		[[ $id == calculator || $id == benchmark || $id == exercise || $id == conventions-lab ]] && level=z
		CARGO_PROFILE_RELEASE_OPT_LEVEL=$level wasm-pack --quiet build --target web --release --no-pack \
			--out-dir "web/pkg-scenes/$id" --out-name "$id" -- --no-default-features --features "scene-$id"
		rm -f "web/pkg-scenes/$id/.gitignore"
	fi
	printf 'build: %-50s %7s bytes, %6s gzipped\n' "$wasm" "$(wc -c < "$wasm")" "$(gzip -9c "$wasm" | wc -c)"
done
