#!/usr/bin/env bash
# Regenerates the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/) from the
# library and the test fixtures. Crash inputs kept as regression seeds (crash-*, named so)
# are left alone. Usage: tools/scripts/fuzz-seeds.sh PATH/TO/setplay
set -euo pipefail
cd "$(dirname "$0")/../.."
setplay_bin=${1:?usage: tools/scripts/fuzz-seeds.sh PATH/TO/setplay}
corpus=tests/fuzz/corpus
mkdir -p $corpus/{text,json,scenario,preview}
find $corpus -type f ! -name 'crash-*' -delete

texts=(setplays/*.setplay tests/fixtures/*.setplay programs/cli/tests/fixtures/*.setplay)
for f in "${texts[@]}"; do
  name=$(echo "${f%.setplay}" | tr / _)
  cp "$f" "$corpus/text/$name.setplay"
  # The JSON form, one line: only what parses converts.
  if "$setplay_bin" convert --to json "$f" > "$corpus/json/$name.json" 2>/dev/null; then
    python3 -c 'import json,sys; p=sys.argv[1]; d=json.load(open(p)); open(p,"w").write(json.dumps(d,separators=(",",":")))' \
      "$corpus/json/$name.json"
  else
    rm -f "$corpus/json/$name.json"
  fi
done

# Scenarios as they are; for the preview, one leading byte picks the setplay (its index in
# setplays/*.setplay, name order, as fuzz_preview.cpp reads them) and the run's options.
library=($(ls setplays/*.setplay | sort))
for f in setplays/*.scenario.json; do
  cp "$f" "$corpus/scenario/"
  base=$(basename "$f"); setplay_name=${base%%.*}
  for i in "${!library[@]}"; do
    [ "${library[$i]}" = "setplays/$setplay_name.setplay" ] || continue
    for flags in 0 48; do  # 48 = 0x30: greedy assignment, no frames
      printf "\\x$(printf %02x $((i | flags)))" > "$corpus/preview/${base%.json}.$flags.bin"
      cat "$f" >> "$corpus/preview/${base%.json}.$flags.bin"
    done
  done
done
du -sh $corpus
