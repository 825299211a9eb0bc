#!/usr/bin/env bash
# Seed the fuzz corpora with the examples and every golden test input.
set -euo pipefail
cd "$(dirname "$0")"
for target in parse check pipeline; do
  mkdir -p "corpus/$target"
  cp ../examples/*.asm "corpus/$target/"
done
for f in ../tests/ui/*/*.asm; do
  name="$(basename "$(dirname "$f")")-$(basename "$f")"
  cp "$f" "corpus/parse/$name"
  cp "$f" "corpus/check/$name"
  cp "$f" "corpus/pipeline/$name"
done
