#!/usr/bin/env bash
# Robustness of the SYCOS pilot (thesis section 7.5.3, Table 7.7 as reconstructed in the seed-000
# digest section 12.9): the Puma's mass, inertia and cg varied while the pilot keeps its nominal
# 20 m/s linear model. Each configuration is trimmed by Puma.fmu itself (start_trimmed); its trim
# controls are read from a 0.01 s run of Puma.fmu and become the servos' initial positions, then
# the ship landing is flown through the master and judged by ship_landing_summary.awk.
#
#   scenarios/robustness_sweep.sh MASTER SHIP_LANDING.ssp PUMA.fmu OUT_DIR [sea_state]
#
# PILOT_SETS="pilot.x=v ..." adds --set options to every scenario run (pilot variations).
# Each line also gives the prediction of the linear pilot-vehicle loop analysis (`rotorsim
# pilot-loop`, src/pilot/closed_loop.hpp: the pilot settings of ship_landing_pilot.ssv and
# PILOT_SETS, the configuration's own trim and unsteady-rotor linearisation at 5-40 m/s, 15 rad/s
# servos): "stable", or the speeds where the loop is unstable. ROTORSIM names the rotorsim tool
# (default: next to MASTER).
# Prints one line per configuration and a summary naming the ones that do not land; exit status 0
# when at least 9 of the 12 land (the issue's requirement), 1 otherwise.
set -uo pipefail
master=$1 ssp=$2 puma=$3 out=$4 sea_state=${5:-0}
here=$(cd "$(dirname "$0")" && pwd)
rotorsim=${ROTORSIM:-$(dirname "$master")/rotorsim}
mkdir -p "$out"
# The pilot's settings for the loop analysis: the scenario's pilot parameters that pilot-loop knows,
# then PILOT_SETS (booleans as 0/1).
known="crossover_gain time_delay controller_step pitch_pd_on pitch_rate_gain pitch_attitude_gain roll_pd_on
  roll_rate_gain roll_attitude_gain heading_pid_on yaw_rate_gain heading_gain heading_integral_gain
  position_correction_on position_gain correction_speed servo_time_constant sas_roll_rate_gain sas_pitch_rate_gain"
pilot_args=()
while read -r name value; do
  for k in $known; do [ "$k" = "$name" ] && pilot_args+=(--pilot "$name=$value"); done
done < <(grep -o 'name="[a-z_0-9]*"><ssv:[A-Za-z]* value="[^"]*"' "$here/ship_landing_pilot.ssv" |
         sed -E 's/name="([a-z_0-9]+)"><ssv:[A-Za-z]+ value="([^"]*)"/\1 \2/; s/ true$/ 1/; s/ false$/ 0/')
for s in ${PILOT_SETS:-}; do
  case "$s" in pilot.*) n=${s#pilot.}; pilot_args+=(--pilot "$(echo "$n" | sed 's/=true$/=1/; s/=false$/=0/')");; esac
done
# Puma defaults (src/vehicle/data/puma.toml, Padfield App. 4B): m 5805 kg, Ixx 9638, Iyy 33240,
# Izz 25889, Ixz 2226 kg m^2. The thesis gives cg positions relative to the rotor hub (RH); our hub is
# 0.0375 m behind the nominal cg (puma.toml [main_rotor] hub), so "x m in front of RH" is
# cg_x = x - 0.0375 m. Configs 3 and 4 scale the inertias with the config-1 mass of 8000 kg (the
# thesis: "scaling the inertias up as well removes" the config-1 fluctuations).
configs=(
  "0|default|"
  "1|m = 8000 kg|mass=8000"
  "2|m = 4500 kg|mass=4500"
  "3|m = 8000 kg, I +50 %|mass=8000 Ixx=14457 Iyy=49860 Izz=38833.5 Ixz=3339"
  "4|m = 8000 kg, I +100 %|mass=8000 Ixx=19276 Iyy=66480 Izz=51778 Ixz=4452"
  "5|x_cg 0.75 m in front of RH|cg_x=0.7125"
  "6|x_cg 0.5 m in front of RH|cg_x=0.4625"
  "7|x_cg 0.4 m behind RH|cg_x=-0.4375"
  "8|x_cg 0.2 m behind RH|cg_x=-0.2375"
  "9|x_cg 0.11 m in front of RH|cg_x=0.0725"
  "10|y_cg 0.6 m right of CL|cg_y=0.6"
  "11|y_cg 0.6 m left of CL|cg_y=-0.6"
)
landed=0 failed=()
printf "%-3s %-28s %-11s %8s %8s %8s %9s  %-22s %s\n" cfg change result t_td[s] err[m] sink[m/s] psi[deg] "loop analysis" note
for c in "${configs[@]}"; do
  IFS='|' read -r n what sets <<< "$c"
  puma_sets=() heli_sets=()
  for s in ${PILOT_SETS:-}; do heli_sets+=(--set "$s"); done
  for s in $sets; do puma_sets+=(--set "$s"); heli_sets+=(--set "heli.$s"); done
  # The linear loop analysis of this configuration.
  loop_sets=()
  for x in $sets; do loop_sets+=(--set "$(echo "$x" | sed 's/^Ixx=/ixx=/; s/^Iyy=/iyy=/; s/^Izz=/izz=/; s/^Ixz=/ixz=/')"); done
  if loop_csv=$("$rotorsim" pilot-loop puma --speed 5:40:5 --format csv "${loop_sets[@]}" "${pilot_args[@]}" 2> "$out/loop_$n.log"); then
    prediction="stable"
  else
    prediction=$(echo "$loop_csv" | awk -F, 'NR > 1 && $7 == "false" { s = s (s ? "," : "") $1 } END { print s ? "unstable " s : "analysis failed" }')
  fi
  # The trim of this configuration, from Puma.fmu itself.
  if ! "$master" run "$puma" --stop 0.01 --step 0.01 --no-progress --set start_trimmed=true --set trim_speed=40 \
       --set initial_altitude=120 "${puma_sets[@]}" --output "$out/trim_$n.csv" 2> "$out/trim_$n.log"; then
    printf "%-3s %-28s %-11s %s\n" "$n" "$what" "NO TRIM" "$(grep -v 'not connected' "$out/trim_$n.log" | tail -1)"
    failed+=("$n ($what): trim failed"); continue
  fi
  trims=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    NR == 2 { printf "%s %s %s %s", $(c["trim_collective"]), $(c["trim_longitudinal_cyclic"]), $(c["trim_lateral_cyclic"]), $(c["trim_tail_collective"]) }' "$out/trim_$n.csv")
  read -r t1 t2 t3 t4 <<< "$trims"
  "$master" run "$ssp" --no-progress --set ship.sea_state="$sea_state" "${heli_sets[@]}" \
    --set actuators.ch1_initial_position="$t1" --set actuators.ch2_initial_position="$t2" \
    --set actuators.ch3_initial_position="$t3" --set actuators.ch4_initial_position="$t4" \
    --output "$out/config_$n.csv" 2> "$out/config_$n.log"
  status=$?
  note=""
  [ $status -ne 0 ] && note=$(grep -v "not connected" "$out/config_$n.log" | grep -o "the helicopter[^(]*" | head -1)
  summary=$(awk -F, -f "$here/ship_landing_summary.awk" "$out/config_$n.csv" 2>&1)
  verdict=$(echo "$summary" | tail -1 | cut -d' ' -f1-2 | sed 's/ (limits://')
  line=$(echo "$summary" | grep '^touchdown at' || true)
  if [ -n "$line" ]; then
    read -r ttd err sink psi <<< "$(echo "$line" | sed -E 's/touchdown at ([-0-9.]+) s: ([-0-9.]+) m from.*sink rate ([-0-9.]+) m\/s.*heading ([-0-9.]+) deg/\1 \2 \3 \4/')"
  else
    ttd=- err=- sink=- psi=-
  fi
  # A touchdown within the limits followed by a failure on the deck (tipping over) is not a landing.
  [ "$verdict" = "LANDED" ] && [ $status -ne 0 ] && note="touched down within the limits, then $note"
  [ "$verdict" != "LANDED" ] && [ $status -eq 0 ] && note="touchdown outside the limits"
  if [ "$verdict" = "LANDED" ] && [ $status -eq 0 ]; then landed=$((landed + 1)); else
    verdict="NOT LANDED"; failed+=("$n ($what)${note:+: $note}"); fi
  printf "%-3s %-28s %-11s %8s %8s %8s %9s  %-22s %s\n" "$n" "$what" "$verdict" "$ttd" "$err" "$sink" "$psi" "$prediction" "$note"
done
echo "landed: $landed of ${#configs[@]} (sea state $sea_state)"
if [ ${#failed[@]} -gt 0 ]; then
  echo "not landed:"
  for f in "${failed[@]}"; do echo "  config $f"; done
fi
[ $landed -ge 9 ]
