#!/usr/bin/env bash
# hybrid_modes: machine B cutting rock of hardness f = 7, 8, 9 ([B] Fig. 11): head load, EM and
# HM power, the working modes; published versus simulated for f = 7 and 8 where the machine's
# data has those targets files.
. "$(dirname "$0")/common.sh"
cols=head_load_torque,em_power,hm_power,total_power,working_mode
step "steady cuts at f = 7, 8, 9"
# published versus simulated only for a machine whose data has its published figures
compare7=(); [ -f "$DATA_B/targets_steady_f7.ini" ] && compare7=(--compare "$DATA_B/targets_steady_f7.ini")
compare8=(); [ -f "$DATA_B/targets_steady.ini" ] && compare8=(--compare "$DATA_B/targets_steady.ini")
"$CUTDRIVE" simulate $DATA_B/steady.ini --set rock.f=7 "${compare7[@]}" --report "$OUT/f7" \
  --trace "$OUT/trace_f7.csv" --trace-columns "$cols" --trace-every 4 --quiet &
"$CUTDRIVE" simulate $DATA_B/steady.ini --set rock.f=8 "${compare8[@]}" --report "$OUT/f8" \
  --trace "$OUT/trace_f8.csv" --trace-columns "$cols" --trace-every 4 --quiet &
wait
"$CUTDRIVE" simulate $DATA_B/steady.ini --set rock.f=9 --report "$OUT/f9" \
  --trace "$OUT/trace_f9.csv" --trace-columns "$cols" --trace-every 4 --quiet
step plots
plot "$OUT/head_load.png" <<'GP'
set title "Machine B, steady cutting: head load torque by rock hardness"
set xlabel "time (s)"; set ylabel "head load (kN m)"; set xrange [2:6]
load(f) = column("head_load_torque_Nm") / 1e3
published = ""
#?B/targets_steady_f7 published = published . ', {{B/targets_steady_f7:head load low}}/1e3 with lines dt 3 lc "gray" title "[B] f = 7: {{B/targets_steady_f7:head load low}}-{{B/targets_steady_f7:head load high}} N m", {{B/targets_steady_f7:head load high}}/1e3 with lines dt 3 lc "gray" notitle'
#?B/targets_steady published = published . ', {{B/targets_steady:head load low}}/1e3 with lines dt 4 lc "gray40" title "[B] f = 8: {{B/targets_steady:head load low}}-{{B/targets_steady:head load high}} N m", {{B/targets_steady:head load high}}/1e3 with lines dt 4 lc "gray40" notitle'
plot "OUT/trace_f7.csv" using "t_s":(load(0)) with lines title "f = 7", "OUT/trace_f8.csv" using "t_s":(load(0)) with lines title "f = 8", \
     "OUT/trace_f9.csv" using "t_s":(load(0)) with lines title "f = 9" @published
GP
plot "$OUT/power.png" <<'GP'
set multiplot layout 2,1 title "Machine B, steady cutting: the EM holds its rated power, the HM follows the load"
set ylabel "EM power (kW)"; set xrange [2:6]
plot "OUT/trace_f7.csv" using "t_s":(column("em_power_W")/1e3) with lines title "f = 7", "OUT/trace_f8.csv" using "t_s":(column("em_power_W")/1e3) with lines title "f = 8", \
     "OUT/trace_f9.csv" using "t_s":(column("em_power_W")/1e3) with lines title "f = 9"
set ylabel "HM power (kW)"; set xlabel "time (s)"
f7 = "f = 7"
#?B/targets_steady_f7 f7 = "f = 7 ([B]: 0-5 kW)"
plot "OUT/trace_f7.csv" using "t_s":(column("hm_power_W")/1e3) with lines title f7, "OUT/trace_f8.csv" using "t_s":(column("hm_power_W")/1e3) with lines title "f = 8", \
     "OUT/trace_f9.csv" using "t_s":(column("hm_power_W")/1e3) with lines title "f = 9"
unset multiplot
GP
