#!/usr/bin/env bash
# Every XML file the project ships is standard XML 1.0 and valid against its schema, and so is the
# XML shipfit writes (issue 20, "standard files"). For each file: xmllint (well-formedness), xmllint
# against the schema its root element names (docs/database.xsd for <shipfit_database>,
# docs/study.xsd for <study>), and Python's xml.etree.ElementTree (expat, a second parser). One line
# per file; exit 1 on any error.
#
# Usage: tests/xml/check_xml.sh [SOURCE_DIR] [SHIPFIT]
#   SOURCE_DIR  the repository (default: two levels above this script)
#   SHIPFIT     the shipfit executable (default: SOURCE_DIR/build/tools/shipfit when it exists);
#               its `shipfit fill` output (docs/filling.md) is checked too
# The files are found, not listed: `git ls-files` (tracked and untracked, not ignored) in a git
# checkout, else `find` (build*/, install*/ and .git/ left out). *.scenario files are checked as XML
# only when they are XML (today they are line-based, docs/gui.md). Needs xmllint (Debian
# libxml2-utils) and python3; ctest runs it as xml.shipped_files_well_formed_and_valid.
set -uo pipefail

root=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
shipfit=${2:-}
if ! cd "$root" 2>/dev/null; then
  echo "check_xml: no such source directory: $root" >&2
  exit 1
fi
root=$(pwd -P)

if ! command -v xmllint >/dev/null 2>&1; then
  echo "check_xml: xmllint not found (Debian: apt-get install libxml2-utils)" >&2
  exit 1
fi
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3 || true)
if [[ -z $python ]]; then
  echo "check_xml: python3 not found" >&2
  exit 1
fi

declare -A schema_of=([shipfit_database]=docs/database.xsd [study]=docs/study.xsd)
xs_schema="{http://www.w3.org/2001/XMLSchema}schema"
failures=0
checked=0

# The root element's name as ElementTree reads it, or "ERROR <message>".
etree_root() {
  "$python" - "$1" <<'EOF'
import sys
import xml.etree.ElementTree as ET
try:
    print(ET.parse(sys.argv[1]).getroot().tag)
except Exception as error:  # ParseError, and anything else that stops the parse
    print("ERROR", error)
    sys.exit(1)
EOF
}

fail() {  # fail FILE MESSAGE [DETAILS]
  echo "FAIL $1: $2"
  [[ -n ${3:-} ]] && sed 's/^/       /' <<<"$3" | head -n 20
  failures=$((failures + 1))
}

# check FILE [LABEL]: the three checks of one file.
check() {
  local file=$1 label=${2:-$1} out root_tag xsd
  checked=$((checked + 1))
  if ! out=$(xmllint --noout "$file" 2>&1); then
    fail "$label" "not well-formed XML 1.0 (xmllint)" "$out"
    return
  fi
  if ! root_tag=$(etree_root "$file"); then
    fail "$label" "xml.etree.ElementTree cannot parse it" "${root_tag#ERROR }"
    return
  fi
  if [[ $root_tag == "$xs_schema" ]]; then
    # A schema: it must compile (a broken schema would also fail every file it validates).
    out=$(xmllint --noout --schema "$file" - <<<'<empty/>' 2>&1)
    if grep -q "failed to compile" <<<"$out"; then
      fail "$label" "the XML Schema does not compile (xmllint)" "$out"
      return
    fi
    echo "ok   $label (XML Schema: well-formed, compiles, ElementTree)"
    return
  fi
  xsd=${schema_of[$root_tag]:-}
  if [[ -z $xsd ]]; then
    fail "$label" "root element <$root_tag> has no schema (known: ${!schema_of[*]}; add one in docs/ and here)"
    return
  fi
  if [[ ! -f $root/$xsd ]]; then
    fail "$label" "schema $xsd is missing"
    return
  fi
  if ! out=$(xmllint --noout --schema "$root/$xsd" "$file" 2>&1); then
    fail "$label" "not valid against $xsd (xmllint)" "$out"
    return
  fi
  echo "ok   $label (<$root_tag>: well-formed, valid against $xsd, ElementTree)"
}

# Is the file XML (first non-blank character '<', after an optional byte-order mark)?
looks_like_xml() {
  "$python" - "$1" <<'EOF'
import sys
data = open(sys.argv[1], "rb").read().lstrip(b"\xef\xbb\xbf").lstrip()
sys.exit(0 if data.startswith(b"<") else 1)
EOF
}

# ---- the shipped files -----------------------------------------------------------------------------
files=()
if git rev-parse --is-inside-work-tree >/dev/null 2>&1 &&
   [[ $(cd "$(git rev-parse --show-toplevel)" && pwd -P) == "$root" ]]; then
  source_of_list="git ls-files"
  while IFS= read -r -d '' f; do files+=("$f"); done < <(
    git ls-files -z --cached --others --exclude-standard -- '*.xml' '*.xsd' '*.scenario' | sort -zu)
else
  source_of_list="find"
  while IFS= read -r -d '' f; do files+=("${f#./}"); done < <(
    find . \( -name .git -o -path './build*' -o -path './install*' \) -prune -o \
         -type f \( -name '*.xml' -o -name '*.xsd' -o -name '*.scenario' \) -print0 | sort -z)
fi

echo "check_xml: ${#files[@]} candidate files in $root (from $source_of_list)"
for f in "${files[@]}"; do
  [[ -f $f ]] || continue  # deleted in the working tree
  if [[ $f == *.scenario ]] && ! looks_like_xml "$f"; then
    echo "skip $f (not XML: a line-based scenario)"
    continue
  fi
  check "$f"
done

# ---- the schema's particulars are the reader's -----------------------------------------------------
# docs/database.xsd enumerates the particular names of Ship::KnownParticulars() (database.cc); a
# particular added to one and not the other is reported here. Skipped when the table is not found.
if [[ -f src/coefficients/database.cc && -f docs/database.xsd ]]; then
  if ! out=$("$python" - src/coefficients/database.cc docs/database.xsd <<'EOF'
import re
import sys
import xml.etree.ElementTree as ET
code = open(sys.argv[1], encoding="utf-8").read()
block = re.search(r"KnownParticulars\(\)\s*\{(.*?)return known;", code, re.S)
if not block:
    print("note: Ship::KnownParticulars() not found in " + sys.argv[1] + "; the particular names are not compared")
    sys.exit(0)
reader = set(re.findall(r'\{\s*"([^"]+)"\s*,\s*"[^"]*"\s*,\s*"', block.group(1)))
xs = "{http://www.w3.org/2001/XMLSchema}"
schema = set()
for t in ET.parse(sys.argv[2]).getroot().iter(xs + "simpleType"):
    if t.get("name") == "particular_name":
        schema = {e.get("value") for e in t.iter(xs + "enumeration")}
if reader != schema:
    print("only in the reader: %s; only in the schema: %s"
          % (", ".join(sorted(reader - schema)) or "-", ", ".join(sorted(schema - reader)) or "-"))
    sys.exit(1)
print("ok   docs/database.xsd names the %d particulars of Ship::KnownParticulars()" % len(reader))
EOF
  ); then
    fail "docs/database.xsd" "its particular names differ from Ship::KnownParticulars() (src/coefficients/database.cc)" "$out"
  else
    echo "$out"
  fi
fi

# ---- the XML shipfit writes ------------------------------------------------------------------------
if [[ -z $shipfit && -x $root/build/tools/shipfit ]]; then shipfit=$root/build/tools/shipfit; fi
if [[ -n $shipfit ]]; then
  if [[ ! -x $shipfit ]]; then
    fail "$shipfit" "the shipfit executable given does not exist or cannot run"
  else
    tmp=$(mktemp -d "${TMPDIR:-/tmp}/shipfit_check_xml.XXXXXX")
    trap 'rm -rf "$tmp"' EXIT
    # shipfit fill (docs/filling.md): a new Abkowitz set, a completed one, and an MMG set.
    for job in "coefficients/partial-example.xml#example-bare filled-example-bare.xml" \
               "coefficients/partial-example.xml#example-partial filled-example-partial.xml" \
               "coefficients/kvlcc2-bare.xml filled-kvlcc2-bare.xml"; do
      read -r ship target <<<"$job"
      if ! log=$("$shipfit" fill --ship "$ship" --out "$tmp/$target" 2>&1); then
        fail "shipfit fill --ship $ship" "the command failed" "$log"
        continue
      fi
      check "$tmp/$target" "(written by shipfit fill --ship $ship) $target"
    done
  fi
else
  echo "note: no shipfit executable (pass it as the second argument); the XML it writes is not checked"
fi

if ((checked == 0)); then
  echo "check_xml: no XML file found in $root" >&2
  exit 1
fi
if ((failures > 0)); then
  echo "check_xml: FAILED: $failures error(s) ($checked XML files checked)"
  exit 1
fi
echo "check_xml: all $checked XML files are well-formed XML 1.0 and valid against their schemas"
