#!/bin/sh
# Make .venv ready for every make target: created by a supported Python, with
# requirements.txt installed.  Run by make; PYTHON may name the interpreter.
#
# .venv/.installed records what the venv was made from (the interpreter and a
# hash of the lock).  When both match, this does nothing.  When only the lock
# changed, it installs the lock again.  When the interpreter changed, or the
# venv was left half-made, it starts over.
set -eu

VENV=.venv
STAMP=$VENV/.installed
PIP_VERSION=26.3
SUPPORTED="3.11, 3.12 or 3.13"

# Prints "version path" for a usable interpreter, or nothing.
identify() {
    command -v "$1" >/dev/null 2>&1 || return 0
    "$1" -c 'import sys; print("%d.%d.%d" % sys.version_info[:3], sys.executable)' 2>/dev/null || true
}

# Succeeds if the "version path" line names a supported version.
supported() {
    case "${1%% *}" in
        3.11.*|3.12.*|3.13.*) return 0 ;;
        *) return 1 ;;
    esac
}

if [ -n "${PYTHON:-}" ]; then
    id=$(identify "$PYTHON")
    if [ -z "$id" ]; then
        echo "PYTHON=$PYTHON does not run.  The book needs Python $SUPPORTED." >&2
        exit 1
    fi
    if ! supported "$id"; then
        echo "PYTHON=$PYTHON is Python ${id%% *} (${id#* }).  The book needs Python $SUPPORTED." >&2
        exit 1
    fi
else
    id=""
    found=""
    for candidate in python3.13 python3.12 python3.11 python3; do
        this=$(identify "$candidate")
        [ -n "$this" ] || continue
        if supported "$this"; then
            id=$this
            break
        fi
        found="$found
    $candidate: Python ${this%% *} (${this#* })"
    done
    if [ -z "$id" ]; then
        echo "No supported Python found.  The book needs Python $SUPPORTED; found:${found:-
    none of python3.13, python3.12, python3.11, python3}" >&2
        echo "Install one (for example 'apt-get install python3'), or name it: make book PYTHON=/path/to/python3.12" >&2
        exit 1
    fi
fi
python=${id#* }

lock_hash=$(cat requirements.txt pyproject.toml | "$python" -c 'import hashlib, sys; print(hashlib.sha256(sys.stdin.buffer.read()).hexdigest()[:16])')
want="python $id
lock $lock_hash"

if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ]; then
    exit 0
fi

made_by=$(sed -n 's/^python //p' "$STAMP" 2>/dev/null || true)
if [ -d "$VENV" ] && [ "$made_by" != "$id" ]; then
    if [ -n "$made_by" ]; then
        echo "Rebuilding $VENV: it was made by Python $made_by, and this run uses Python $id."
    else
        echo "Rebuilding $VENV: it was not finished, or not made by this Makefile."
    fi
    rm -rf "$VENV"
fi

if [ ! -x "$VENV/bin/python" ]; then
    echo "Creating $VENV with Python $id (the first run installs everything: a few minutes)."
    if ! "$python" -m venv "$VENV"; then
        rm -rf "$VENV"
        minor=$(echo "$id" | cut -d. -f1,2)
        echo "Python $id cannot create a virtual environment.  On Debian or Ubuntu: apt-get install python$minor-venv" >&2
        exit 1
    fi
fi

rm -f "$STAMP"
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check "pip==$PIP_VERSION"
"$VENV/bin/python" -m pip install --quiet -r requirements.txt
printf '%s\n' "$want" > "$STAMP"
