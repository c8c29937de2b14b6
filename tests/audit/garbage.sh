#!/bin/sh
# Fake reconstructor that writes a file no mesh reader accepts.
echo "this is not a mesh" > "$2"
