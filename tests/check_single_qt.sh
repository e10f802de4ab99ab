#!/bin/sh
# The binary links Qt 6 and no other Qt major version (VTK's and OpenCV's Debian packages would pull
# Qt 5 in as dependencies, and two Qts in one process crash).
set -eu
libs=$(ldd "$1")
echo "$libs" | grep -q 'libQt6Core' || { echo "$1 does not link Qt 6" >&2; exit 1; }
if echo "$libs" | grep -E 'libQt[0-57-9][A-Za-z]' >&2; then
    echo "$1 links another Qt than Qt 6 (above)" >&2
    exit 1
fi
