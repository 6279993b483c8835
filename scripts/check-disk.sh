#!/usr/bin/env bash
# Refuses to start the Python set-up when the disk cannot hold it: the virtual environment takes
# about 1.9 GB once installed, and pip unpacks each wheel in the temporary directory on the way.
set -euo pipefail
NEED_MB=${ROVERSCAN_SETUP_NEED_MB:-2200}
venv_dir=${1:-.venv}
target=$venv_dir
while [ ! -e "$target" ]; do target=$(dirname "$target"); done
free_mb=$(df -Pm "$target" | awk 'NR == 2 {print $4}')
if [ "$free_mb" -lt "$NEED_MB" ]; then
    echo "setup needs about $NEED_MB MB free for $venv_dir, but $(df -Pm "$target" | awk 'NR == 2 {print $6}') has $free_mb MB free; free some space and run make again" >&2
    exit 1
fi
