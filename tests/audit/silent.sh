#!/bin/sh
# Fake reconstructor that succeeds (exit 0) but writes no mesh.
exit 0
