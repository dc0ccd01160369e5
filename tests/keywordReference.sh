#!/bin/bash
# doc/reference.md lists every keyword the solver's readers accept and none they do not:
# the keywords of every checkKeywords list (demProperties, couplingProperties, momentumExchange),
# the PIMPLE switches the solver reads, and tankFeeding's caseParameters, against the first
# column of the reference's tables. The check is first run on a copy of the readers with a
# planted keyword, which it must report.
top=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check() {  # source-tree reference: prints the differences, exit 1 if any
    /usr/bin/python3 - "$1" "$2" <<'PY'
import glob, os, re, sys
src, ref = sys.argv[1:3]
accepted = set()
for f in glob.glob(os.path.join(src, "solver", "**", "*.[CH]"), recursive=True):
    s = open(f).read()
    for m in re.finditer(r"checkKeywords\s*\((.*?)\);", s, re.S):
        accepted |= set(re.findall(r'"(\w+)"', m.group(1)))
    accepted |= set(re.findall(r'pimpleDict\.getOrDefault<\w+>\(\s*"(\w+)"', s))
for line in open(os.path.join(src, "tutorials", "tankFeeding", "caseParameters")):
    m = re.match(r"([A-Za-z]\w*)=", line)
    if m:
        accepted.add(m.group(1))
accepted.discard("couplingProperties")  # the dictionary's own name in a message, not a keyword
documented = set(re.findall(r"^\| `([A-Za-z]\w*)`", open(ref).read(), re.M))
missing, extra = sorted(accepted - documented), sorted(documented - accepted)
for k in missing:
    print("  accepted but not in %s: %s" % (os.path.basename(ref), k))
for k in extra:
    print("  in %s but accepted by no reader: %s" % (os.path.basename(ref), k))
print("  %d keywords accepted, %d documented" % (len(accepted), len(documented)))
sys.exit(1 if missing or extra else 0)
PY
}
fails=0
# the check must see a keyword planted in a reader's list
mkdir -p "$work/tree/tutorials/tankFeeding"
cp -r "$top/solver" "$work/tree/"
cp "$top/tutorials/tankFeeding/caseParameters" "$work/tree/tutorials/tankFeeding/"
sed -i 's/"materials", "pairs", "contactModel", "timeStep", "skin", "walls",/"materials", "pairs", "contactModel", "timeStep", "skin", "walls", "plantedKeyword",/' \
    "$work/tree/solver/coupling/dem/demPropertiesReader.C"
if check "$work/tree" "$top/doc/reference.md" > "$work/planted.log" && ! grep -q plantedKeyword "$work/planted.log"; then
    echo "FAIL the check did not report a keyword planted in demPropertiesReader.C"; fails=$((fails + 1))
elif grep -q "accepted but not in reference.md: plantedKeyword" "$work/planted.log"; then
    echo "PASS a keyword planted in demPropertiesReader.C is reported: $(grep plantedKeyword "$work/planted.log" | sed 's/^ *//')"
else
    echo "FAIL the planted keyword check"; cat "$work/planted.log"; fails=$((fails + 1))
fi
if check "$top" "$top/doc/reference.md" > "$work/tree.log"; then
    echo "PASS doc/reference.md lists every keyword the readers accept and no other: $(tail -1 "$work/tree.log" | sed 's/^ *//')"
else
    echo "FAIL doc/reference.md and the readers differ:"; cat "$work/tree.log"; fails=$((fails + 1))
fi
echo "keywordReference: $fails failed"
[ $fails = 0 ]
