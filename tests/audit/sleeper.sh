#!/bin/sh
# Fake reconstructor that never finishes in time: a background child and a wait, so that
# only a kill of the whole process group ends both.
sleep 60 &
wait
