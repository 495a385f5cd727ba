# yaml-language-server: $schema=../../schema/engine-v1.schema.json
#
# F-16 afterburning turbofan: throttle gearing (tgear.m), power-level lag (pdot.m, rtau.m) and
# thrust tables (F16_engine.m, F16_engine_setup.m), NASA TM-2003-212145 section V "F-16 SIMULATION",
# "Engine Model and Database".  Other aircraft of the report (F-106B, F-4, X-31, A-7) reuse this
# engine scaled: set the include's `scale`, or scale_idle/scale_mil/scale_max, and for a dry engine
# afterburner: 0 (see the constants below).
format_version: 1
kind: engine

meta:
  name: F-16 engine (F110-GE-100 / F100-PW-220 class, Stevens & Lewis model)
  description: >
    Throttle gearing P_c(throttle), first-order power-level lag with the rtau time-constant rules,
    and thrust blended between idle, military and maximum tables of (h, Mach) by power level P_a.
  references:
    - id: garza2003
      citation: >
        Garza, F. R. and Morelli, E. A., "A Collection of Nonlinear Aircraft Simulations in MATLAB",
        NASA TM-2003-212145, January 2003. Section V, F-16 SIMULATION, Engine Model and Database.
    - id: nasa_f16_prop_dml
      citation: >
        "F-16 propulsion model (a la Stevens & Lewis)", DAVE-ML, B. Jackson, NASA LaRC, 2012-08-07
        (Initial version). Repository nasa/simupy-flight, commit 70754e6916afc206e8c0abb386d1a9c98bf8f561,
        file NESC_data/All_models/F16_package/F16_S119_source/F16_prop.dml. Tables from Stevens & Lewis,
        Aircraft Control and Simulation, 2nd ed. (ISBN 0-471-37145-9).
      url: https://github.com/nasa/simupy-flight/blob/70754e6916afc206e8c0abb386d1a9c98bf8f561/NESC_data/All_models/F16_package/F16_S119_source/F16_prop.dml
  notes: >
    Spec vs DAVE-ML: (1) F16_prop.dml has only the thrust part (no gearing or lag); its blend
    FEX = T_IDLE + PWR (T_MIL - T_IDLE)/50 for PWR < 50, else T_MIL + (PWR - 50)(T_MAX - T_MIL)/50,
    is the spec's blend (MIL_PWR = 50), so no choice was needed.
    (2) The DML tables are indexed (Mach, altitude) and say extrapolate="neither" (clamp) on both axes;
    here they are (h, mach) as the spec writes T(h, M), with linear extrapolation as section II says.
    All 9 DML check cases lie inside 0 <= h <= 50000 ft, 0 <= M <= 1, so the choice does not affect them.
    (3) In the pdot rules, 1/tau* = rtau(P_c - P_a) is evaluated with the substituted command
    (60 or 40 when P_c and P_a are on opposite sides of 50), as Stevens & Lewis's PDOT does; the spec
    reuses the symbol P_c for both.

constants:
  - source: garza2003
    description: Throttle gearing (tgear.m) and power-lag rules (pdot.m, rtau.m), section V equations.
    values:
      # tgear: P_c = gear_lo * th for th <= gear_break, else gear_hi * th + gear_offset
      # (a linear gearing P_c = 100 th, as the A-7's, is gear_lo: 100, gear_break: 1)
      gear_break: 0.77
      gear_lo: 64.94
      gear_hi: 217.38
      gear_offset: -117.38
      # pdot: above/below this power level the afterburner is lit/unlit
      lag_switch: 50.0
      lag_cmd_up: 60.0     # P_c used while lighting the burner (P_c >= 50, P_a < 50)
      lag_cmd_down: 40.0   # P_c used while leaving the burner (P_c < 50, P_a >= 50)
      rtau_fast: 5.0       # 1/tau when P_a >= 50, 1/s
      # rtau(dp): 1.0 for dp <= 25, 0.1 for dp >= 50, else 1.9 - 0.036 dp  (1/s)
      rtau_dp_lo: 25.0
      rtau_dp_hi: 50.0
      rtau_lo: 1.0
      rtau_hi: 0.1
      rtau_a: 1.9
      rtau_b: 0.036
    units: {gear_lo: percent, gear_hi: percent, gear_offset: percent, lag_switch: percent,
            lag_cmd_up: percent, lag_cmd_down: percent, rtau_fast: 1/s, rtau_dp_lo: percent,
            rtau_dp_hi: percent, rtau_lo: 1/s, rtau_hi: 1/s, rtau_a: 1/s, rtau_b: 1/(s percent)}
  - source: garza2003
    description: >
      Thrust blend (F16_engine.m): mil thrust at mil_power, max at max_power.  afterburner: 0 drops the
      max table and blends idle -> mil linearly over 0..max_power (the A-7's T_idle + 0.01 (T_mil - T_idle) P_a).
      scale_* multiply the idle/mil/max tables (the F-106B scales mil and max separately); all 1 for the F-16.
    values:
      mil_power: 50.0
      max_power: 100.0
      afterburner: 1.0
      scale_idle: 1.0
      scale_mil: 1.0
      scale_max: 1.0

tables:
  # F16_prop.dml T_IDLE_table / T_MIL_table / T_MAX_table, lb; written by tools/f16_from_daveml.py
  T_IDLE:
    axes:
      - {name: h_ft, extrapolate: linear}   # 0 .. 50000 ft
      - {name: mach, extrapolate: linear}   # 0 .. 1
    file: ../tables/f16/thrust.csv
    column: T_IDLE
    units: lb
    description: Idle thrust (P_a = 0).
    source: nasa_f16_prop_dml
  T_MIL:
    axes:
      - {name: h_ft, extrapolate: linear}
      - {name: mach, extrapolate: linear}
    file: ../tables/f16/thrust.csv
    column: T_MIL
    units: lb
    description: Military (max dry) thrust (P_a = 50).
    source: nasa_f16_prop_dml
  T_MAX:
    axes:
      - {name: h_ft, extrapolate: linear}
      - {name: mach, extrapolate: linear}
    file: ../tables/f16/thrust.csv
    column: T_MAX
    units: lb
    description: Maximum (full afterburner) thrust (P_a = 100).
    source: nasa_f16_prop_dml

variables:
  thrust_idle: {expr: "scale_idle * T_IDLE(h, mach)", units: lb}
  thrust_mil: {expr: "scale_mil * T_MIL(h, mach)", units: lb}
  thrust_max: {expr: "scale_max * T_MAX(h, mach)", units: lb}
  # pdot.m: the command the lag actually follows
  lag_command:
    expr: >
      piecewise(command >= lag_switch and power < lag_switch, lag_cmd_up,
                command < lag_switch and power >= lag_switch, lag_cmd_down,
                command)
    units: percent
  # rtau.m, of dp = lag_command - P_a
  rtau_star:
    expr: >
      piecewise(lag_command - power <= rtau_dp_lo, rtau_lo,
                lag_command - power >= rtau_dp_hi, rtau_hi,
                rtau_a - rtau_b * (lag_command - power))
    units: 1/s
  inv_tau:
    expr: where(power >= lag_switch, rtau_fast, rtau_star)
    units: 1/s

# tgear.m: commanded power P_c, percent, from throttle in [0, 1]
command: where(throttle <= gear_break, gear_lo * throttle, gear_hi * throttle + gear_offset)

# pdot.m: dP_a/dt = (1/tau_eng) (P_c - P_a), percent/s
power_dot: inv_tau * (lag_command - power)

# F16_engine.m: T = T_idle + (T_mil - T_idle) P_a/50 for P_a < 50, else T_mil + (T_max - T_mil)(P_a - 50)/50
thrust: >
  where(afterburner > 0,
        where(power < mil_power,
              thrust_idle + (thrust_mil - thrust_idle) * power / mil_power,
              thrust_mil + (thrust_max - thrust_mil) * (power - mil_power) / (max_power - mil_power)),
        thrust_idle + (thrust_mil - thrust_idle) * power / max_power)
power_units: percent
