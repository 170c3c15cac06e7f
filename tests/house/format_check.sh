#!/usr/bin/env bash
# Every C++ source of the repository is as clang-format (the .clang-format at
# its root: Google's style, 120 columns) writes it; the first files that are
# not, and the command that fixes them, are printed.
#
#   tests/house/format_check.sh SOURCE_DIR
set -euo pipefail
cd "$1"
mapfile -t files < <(find model problems solver cli python tests bench -name '*.cpp' -o -name '*.hpp' | sort)
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]} > 0)); then
  echo "not as clang-format writes them (${#bad[@]} of ${#files[@]} files): ${bad[*]:0:10}"
  echo "fix: clang-format -i ${bad[*]:0:10}"
  exit 1
fi
echo "format: ${#files[@]} C++ files as clang-format writes them"
