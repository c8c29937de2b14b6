#!/bin/sh
# Fake reconstructor that crashes: the shell kills itself with SIGSEGV before writing anything.
kill -SEGV $$
