#!/bin/sh
# Fake external reconstructor for `isopeel audit` (tests/robustness_test.cpp): ignores the
# points ($2) and "reconstructs" by copying the corpus file $1 to the output path $3, so the
# audit reads a known malformed mesh. Usage: copy_reconstructor.sh CORPUS_FILE {in} {out}.EXT
test -f "$2" || exit 3
cp "$1" "$3"
