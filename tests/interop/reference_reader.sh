# Sourced by run_interop.sh and check_recording.sh: installs the reference reader (tests/interop/package.json,
# exact versions pinned by package-lock.json) into a folder of its own with `npm ci`, once; later calls reuse
# it while the lock file is unchanged. check_mcap.mjs is copied beside node_modules, where Node's module
# resolution finds the packages; so is foxglove_client.mjs, the live view's Foxglove WebSocket client.
#   pogo_reference_reader DIR   ->  sets POGO_CHECK_MCAP to DIR/check_mcap.mjs (damage_mcap.mjs beside it) and
#                                   POGO_FOXGLOVE_CLIENT to DIR/foxglove_client.mjs
pogo_reference_reader() {
  local dir="$1"
  local here
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    echo "FAIL: the MCAP interoperability check needs Node.js and npm (node: $(command -v node || echo missing)," \
         "npm: $(command -v npm || echo missing)); on Debian: apt-get install nodejs npm (deploy/pogo test does it)" >&2
    return 1
  fi
  local major
  major="$(node -p 'process.versions.node.split(".")[0]')"
  if [ "$major" -lt 18 ]; then
    echo "FAIL: Node.js $(node --version) is too old for the reference reader; 18 or newer is needed" >&2
    return 1
  fi
  mkdir -p "$dir"
  cp "$here/package.json" "$here/check_mcap.mjs" "$here/damage_mcap.mjs" "$here/foxglove_client.mjs" "$here/foxglove_churn.mjs" "$here/foxglove_publish.mjs" "$here/foxglove_load.mjs" "$dir/"
  if ! cmp -s "$here/package-lock.json" "$dir/.installed-package-lock.json" || [ ! -d "$dir/node_modules" ]; then
    cp "$here/package-lock.json" "$dir/package-lock.json"
    echo "reference reader: npm ci into $dir" >&2
    rm -f "$dir/.installed-package-lock.json"
    if ! (cd "$dir" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >"$dir/npm-ci.log" 2>&1); then
      cat "$dir/npm-ci.log" >&2
      echo "FAIL: npm ci of the reference reader failed (log above, also in $dir/npm-ci.log)" >&2
      return 1
    fi
    cp "$here/package-lock.json" "$dir/.installed-package-lock.json"
  fi
  POGO_CHECK_MCAP="$dir/check_mcap.mjs"
  POGO_FOXGLOVE_CLIENT="$dir/foxglove_client.mjs"
}
