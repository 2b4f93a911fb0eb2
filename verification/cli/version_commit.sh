#!/usr/bin/env bash
# Rung `cli` — `ridgedem --version` names the commit the binary was built from (stamped at build time, so an
# incremental build after a new commit reports the new one): it must equal `git rev-parse --short=12 HEAD` of
# the source. Outside a git checkout (a tarball) the test is skipped (exit 77). Exact string comparison.
set -u
exe="$1" src="$2"
head=$(git -C "$src" rev-parse --short=12 HEAD 2>/dev/null) || { echo "not a git checkout: skipped"; exit 77; }
got=$("$exe" --version | sed -n 's/^ridgedem [^ ]* (\(.*\))$/\1/p')
if [ "$got" != "$head" ]; then
  echo "FAIL: ridgedem --version reports commit '$got', the source is at $head (rebuild after committing?)"
  exit 1
fi
echo "version_commit: $got = HEAD"
