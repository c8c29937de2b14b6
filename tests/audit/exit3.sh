#!/bin/sh
# Fake reconstructor that fails: a message on stderr, exit status 3, no output file.
echo "fake reconstructor: giving up" >&2
exit 3
