#!/usr/bin/env bash
# The validation: every case against its reference, validation/report.md and the figures.
# A thin wrapper kept for old habits; the work is validation/validate.py (also `undex validate`
# and `make validate`). Usage: validation/validate.sh [path/to/undex] [validate.py options]
set -euo pipefail
cd "$(dirname "$0")/.."
undex=${1:-build/bin/undex}
shift || true
exec /usr/bin/python3 validation/validate.py --undex "$undex" "$@"
