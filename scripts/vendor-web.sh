#!/usr/bin/env bash
# Rebuilds crates/uvs-cli/web/vendor/deps.js (the viewer's JavaScript dependencies, bundled into
# one ES module) and LICENSES.txt from npm, at the pinned versions below. The result is committed
# and embedded in uvs-cli, so neither a build nor the page needs npm or the internet; run this only
# to change a version. Needs node and npm.
set -euo pipefail
cd "$(dirname "$0")/.."
VENDOR=crates/uvs-cli/web/vendor
# The bundled packages and their dependencies, all pinned (npm would otherwise take the newest
# version a range allows).
PINS=(three@0.187.0 @mcap/core@2.2.2 @foxglove/crc@0.0.3 heap-js@2.7.3 tslib@2.9.1 fzstd@0.1.1 esbuild@0.28.2)
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp "$VENDOR/entry.js" "$work/"
(cd "$work" && npm init -y >/dev/null && npm install --no-audit --no-fund --silent "${PINS[@]}")
"$work/node_modules/.bin/esbuild" "$work/entry.js" --bundle --format=esm --minify \
    --legal-comments=none --outfile="$VENDOR/deps.js" --log-level=warning
# The licences of every package in the bundle (esbuild's metafile would list them; these are the
# packages and their dependencies as npm resolved them).
{
    echo "Licences of the JavaScript bundled in deps.js (scripts/vendor-web.sh)."
    for pkg in three @mcap/core @foxglove/crc heap-js tslib fzstd; do
        dir="$work/node_modules/$pkg"
        version="$(node -p "require('$dir/package.json').version")"
        license="$(node -p "require('$dir/package.json').license")"
        echo
        echo "==== $pkg $version ($license) ===="
        cat "$dir"/LICENSE* 2>/dev/null || echo "(the package ships no licence file; its package.json declares $license)"
    done
} > "$VENDOR/LICENSES.txt"
echo "vendor-web: wrote $VENDOR/deps.js ($(wc -c < "$VENDOR/deps.js") bytes) and LICENSES.txt"
