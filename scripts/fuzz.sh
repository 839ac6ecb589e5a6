#!/usr/bin/env bash
# Fuzzes every input reader with libFuzzer (clang, AddressSanitizer + UBSan): builds build-fuzz/
# with -DIRME_BUILD_FUZZERS=ON, seeds a corpus per target from the tests and examples, and runs
# each target for SECONDS (default 60). Findings (crashing inputs) go to build-fuzz/findings/.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]      (docs: CONTRIBUTING.md, "Fuzzing")
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(fuzz_project_json fuzz_respond_json fuzz_material_json fuzz_lab_csv
                                fuzz_measured_csv fuzz_traffic_temperature_csv fuzz_set_values
                                fuzz_weather_csv fuzz_climate_tables fuzz_traffic_json fuzz_design_project)
command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (scripts/setup.sh installs it)" >&2; exit 1; }
launcher=(); command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" \
      -DIRME_BUILD_FUZZERS=ON -DIRME_BUILD_TESTS=OFF -DIRME_BUILD_BENCHMARKS=OFF -DIRME_BUILD_EXAMPLES=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]}"

# Seed corpora (rewritten each run; what libFuzzer adds stays in build-fuzz/corpus/<target>).
seeds=build-fuzz/seeds
rm -rf "$seeds"
mkdir -p "$seeds"/{fuzz_project_json,fuzz_respond_json,fuzz_material_json,fuzz_lab_csv,fuzz_measured_csv,fuzz_traffic_temperature_csv,fuzz_set_values}
mkdir -p "$seeds"/{fuzz_weather_csv,fuzz_climate_tables,fuzz_traffic_json,fuzz_design_project}
cp tests/simulate/data/short-project.json examples/hvs-section/project.json "$seeds/fuzz_project_json/" 2>/dev/null || true
cp data/materials/*.json "$seeds/fuzz_material_json/"
for f in tests/data/lab/*/*.csv; do cp "$f" "$seeds/fuzz_lab_csv/$(basename "$(dirname "$f")")-$(basename "$f")"; done
cp examples/hvs-section/measured-synthetic.csv "$seeds/fuzz_measured_csv/"
if command -v python3 >/dev/null; then
  python3 - "$seeds/fuzz_respond_json" <<'PY'
import json, sys
cases = json.load(open("tests/data/lea/cases.json"))["cases"]
for i, c in enumerate(cases):
    json.dump(c["input"], open(f"{sys.argv[1]}/case{i:02d}.json", "w"))
json.dump({"cases": [c["input"] for c in cases[:3]]}, open(f"{sys.argv[1]}/batch.json", "w"))
PY
else
  cp tests/data/lea/cases.json "$seeds/fuzz_respond_json/"
fi
printf 'hour,repetitions,load_kN\n0,50000,40\n1,50000,40\n2,25000,80\n' >"$seeds/fuzz_traffic_temperature_csv/traffic.csv"
printf 'hour,depth_m,temperature_C\n0,0,20\n0,0.2,18\n3000,0,25\n3000,0.2,21\n' >"$seeds/fuzz_traffic_temperature_csv/temps.csv"
printf '/shift_factor=2\n/layers/4/E0=70e6\n' >"$seeds/fuzz_set_values/a"
printf '/name="x"\n/measurements/stations=["1","2"]\n/temperature={"constant_C": 25}\n' >"$seeds/fuzz_set_values/b"
printf '/traffic/phases/0/repetitions=1000\n/layers/0/thickness="50 mm"\n' >"$seeds/fuzz_set_values/c"
# Weather: the first rows of the shared years (whole files exceed -max_len), the same with a
# "climate" line mapping the columns, and '+' rows spliced over the start of the Sacramento year.
for f in data/climate/tmy3_*_hourly.csv; do head -n 30 "$f" >"$seeds/fuzz_weather_csv/$(basename "$f" .csv)-head.csv"; done
{ echo '{"weather_columns": {"dry_bulb_C": "T", "ghi_Wm2": "G"}, "absorptivity": 0.9, "deep_depth": "3 m"}'
  head -n 5 data/climate/tmy3_724839_sacramento_hourly.csv | sed '1s/dry_bulb_C/T/; 1s/ghi_Wm2/G/'; } >"$seeds/fuzz_weather_csv/mapped.csv"
{ printf '+'; sed -n 2,4p data/climate/tmy3_724839_sacramento_hourly.csv; } >"$seeds/fuzz_weather_csv/splice.csv"
{ echo '{"emissivity": 0.8, "spin_up_years": 0}'; printf '+'; sed -n 2,3p data/climate/tmy3_724839_sacramento_hourly.csv; } \
  >"$seeds/fuzz_weather_csv/splice-mapped.csv"
printf '+1,1,1,1994,1e300,6.1,97,3.0,140,0,0,0,10,10,1020\n' >"$seeds/fuzz_weather_csv/splice-extreme-air.csv"
{ echo '{"deep_temperature_C": 1e300}'; printf '+'; sed -n 2p data/climate/tmy3_724839_sacramento_hourly.csv; } \
  >"$seeds/fuzz_weather_csv/splice-extreme-deep.csv"
# Climate tables: depth tables (also read as surface files) and a surface file's start.
printf 'hour,depth_m,temperature_C\n0,0,20\n0,0.2,18\n3000,0,25\n3000,0.2,21\n8000,0.05,30\n' >"$seeds/fuzz_climate_tables/depth.csv"
printf 'hour,temperature_C,depth_m\n0,10,0\n1,11,0\n2,12.5,0.1\n' >"$seeds/fuzz_climate_tables/surface.csv"
# Traffic objects and design projects.
cp examples/design-sacramento/traffic.json "$seeds/fuzz_traffic_json/"
cp examples/design-sacramento/project.json "$seeds/fuzz_design_project/"
if command -v python3 >/dev/null; then
  python3 - "$seeds" <<'PY'
import json, sys
out = sys.argv[1]
mc = json.load(open("tests/data/design-mc/project.json"))
json.dump(mc["traffic"], open(f"{out}/fuzz_traffic_json/design-mc.json", "w"))
extreme = json.loads(json.dumps(mc["traffic"]))
extreme["volume"] = {"traffic_index": 1e300}  # totals that overflow (refused since issue 11)
json.dump(extreme, open(f"{out}/fuzz_traffic_json/extreme-ti.json", "w"))
mc.pop("variability", None)
for layer in mc["layers"]:  # the fuzz target resolves names in examples/design-sacramento
    if "material" in layer:
        layer["material"] = "../../tests/data/design-mc/" + layer["material"]
json.dump(mc, open(f"{out}/fuzz_design_project/design-mc.json", "w"))
sac = json.load(open("examples/design-sacramento/project.json"))
sac["traffic"] = json.load(open("examples/design-sacramento/traffic.json"))
sac.pop("climate")
sac["temperature"] = {"daily_cycle": {"mean_C": 18, "amplitude_C": 8}}
json.dump(sac, open(f"{out}/fuzz_design_project/inline-traffic.json", "w"))
PY
fi

mkdir -p build-fuzz/findings
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  log="build-fuzz/findings/$t.log"
  if build-fuzz/fuzz/"$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$t/" \
       "build-fuzz/corpus/$t" "$seeds/$t" >"$log" 2>&1; then
    result=clean
  else
    result="FINDING (see $log and build-fuzz/findings/$t/)"
    status=1
  fi
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | awk '{print $2}')
  echo "fuzz: $t: ${execs:-?} executions in ${seconds} s: $result"
done
exit $status
