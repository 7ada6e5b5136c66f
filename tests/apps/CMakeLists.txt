# Command-line tests of the pkmfe binary (label `cli`): the examples solve (exit 0), each class
# of bad input gives exit 2 (exit 1 for a mechanism) and one stderr line naming file:line and
# the key; the VTK output is parsed back and compared with results.json.
if(NOT TARGET pkmfe_cli)
  return()
endif()

set(PKMFE_BAD ${CMAKE_CURRENT_SOURCE_DIR}/bad)
set(PKMFE_EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
set(PKMFE_CLI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)

# pkmfe_cli_test(NAME RC ARGS a|b|c [STDERR s1|s2] [STDOUT s1|s2] [ONE_LINE])
function(pkmfe_cli_test name rc)
  cmake_parse_arguments(T "ONE_LINE" "ARGS;STDERR;STDOUT" "" ${ARGN})
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} -DPKMFE=$<TARGET_FILE:pkmfe_cli> "-DARGS=${T_ARGS}"
                   -DRC=${rc} "-DSTDERR=${T_STDERR}" "-DSTDOUT=${T_STDOUT}"
                   -DONE_LINE=${T_ONE_LINE} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

# pkmfe_bad_input_tests(PREFIX COMMAND FILE_PREFIX CASE...), each CASE "name|line|key|what": the
# test cli.PREFIX<name> runs `pkmfe COMMAND bad/FILE_PREFIX<name>.yaml` and expects exit 2 and
# one stderr line "bad/FILE_PREFIX<name>.yaml:<line>: <key>: ..." holding <what>.
function(pkmfe_bad_input_tests prefix command file_prefix)
  foreach(case IN LISTS ARGN)
    string(REPLACE "|" ";" f "${case}")
    list(GET f 0 name)
    list(GET f 1 line)
    list(GET f 2 key)
    list(GET f 3 what)
    set(file ${PKMFE_BAD}/${file_prefix}${name}.yaml)
    pkmfe_cli_test(${prefix}${name} 2 ARGS "${command}|${file}"
                   STDERR "${file}:${line}: ${key}: |${what}" ONE_LINE)
  endforeach()
endfunction()

# ---- the examples ---------------------------------------------------------------------------
foreach(ex cantilever portal_frame two_beams_pinned four_bar tripod_3rps)
  pkmfe_cli_test(solve.${ex} 0
                 ARGS "solve|${PKMFE_EXAMPLES}/${ex}.yaml|--out|${PKMFE_CLI_OUT}/${ex}|--vtk"
                 STDOUT "mobility 0|modal: 6 modes")
  pkmfe_cli_test(info.${ex} 0 ARGS "info|${PKMFE_EXAMPLES}/${ex}.yaml" STDOUT "mobility 0")
endforeach()
pkmfe_cli_test(solve.cantilever_tip 0 ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml"
               STDOUT "tip u = [0, 0, -0.01905] m|8.355 8.355")
pkmfe_cli_test(solve.quiet 0 ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml|-q")
pkmfe_cli_test(solve.verbose 0 ARGS "-v|solve|${PKMFE_EXAMPLES}/cantilever.yaml|--threads|2"
               STDERR "reading|solving|total")
pkmfe_cli_test(solve.modes_option 0
               ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml|--modes|3|--out|${PKMFE_CLI_OUT}/m3|--format|json"
               STDOUT "modal: 3 modes")
# ---- transient analyses (pkmfe simulate) -----------------------------------------------------
# `solve` runs static/modal/cartesian only and points at `simulate` for the transient block.
pkmfe_cli_test(solve.transient_note 0 ARGS "solve|${PKMFE_EXAMPLES}/cantilever_step.yaml"
               STDOUT "static 'tip_load'|transient: not run by 'pkmfe solve'; run 'pkmfe simulate")
pkmfe_cli_test(info.transient 0 ARGS "info|${PKMFE_EXAMPLES}/cantilever_step.yaml"
               STDOUT "transient ida to 1 s, 1 loads, 2 outputs")
pkmfe_cli_test(simulate.cantilever_step 0
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--out|${PKMFE_CLI_OUT}/step|--vtk"
               STDOUT "transient (ida, damping|1001 output times|tip: peak")
pkmfe_cli_test(simulate.release_modal 0
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_release.yaml|-q")
pkmfe_cli_test(simulate.overrides 0
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--method|cvode|--t-end|0.05|--dt-out|0.01"
               STDOUT "transient (cvode|6 output times over 0.05 s")
# Without a transient block, --t-end applies every load case as a step at t = 0.
pkmfe_cli_test(simulate.no_block_t_end 0
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever.yaml|--t-end|0.02|--method|modal|--modes|6"
               STDOUT "transient (modal|1001 output times over 0.02 s|tip: peak")
pkmfe_cli_test(simulate.progress 0
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--t-end|0.05"
               STDERR "pkmfe simulate [########################################] t = 0.05      / 0.05 s")
# Along a family file's trajectory (a shortened copy of examples/schonflies_move.yaml).
set(PKMFE_MOVE ${CMAKE_CURRENT_SOURCE_DIR}/schonflies_move_short.yaml)
pkmfe_cli_test(simulate.trajectory 0 ARGS "simulate|${PKMFE_MOVE}"
               STDOUT "trajectory (ida, damping rayleigh|peak deviation|residual amplitude|settling time not settled within 0.05 s")
pkmfe_cli_test(info.trajectory 0 ARGS "info|${PKMFE_MOVE}"
               STDOUT "trajectory ida, move 0.221 s + settle window 0.05 s (pkmfe simulate)")
pkmfe_cli_test(solve.trajectory_note 0 ARGS "solve|${PKMFE_MOVE}"
               STDOUT "run 'pkmfe simulate")
pkmfe_cli_test(bad.simulate_trajectory_t_end 2 ARGS "simulate|${PKMFE_MOVE}|--t-end|1"
               STDERR "schonflies_move_short.yaml: --t-end: not allowed with a trajectory|plus analysis.transient.settle_window (0.05 s)"
               ONE_LINE)
pkmfe_cli_test(bad.simulate_trajectory_modal 2 ARGS "simulate|${PKMFE_MOVE}|--method|modal"
               STDERR "--method: 'modal' is not available along a trajectory" ONE_LINE)
# A family file at a frozen pose: the platform body recorded; the first peak of the step
# response comes at half the first period (f1 = 21.0 Hz: 23.8 ms).
pkmfe_cli_test(simulate.family_step 0
               ARGS "simulate|${CMAKE_CURRENT_SOURCE_DIR}/schonflies_step.yaml|--out|${PKMFE_CLI_OUT}/family_step"
               STDOUT "transient (ida, damping rayleigh|platform: peak | m at t = 0.024 s")
pkmfe_cli_test(simulate_help 0 ARGS "simulate|--help"
               STDOUT "--out|--method|--t-end|--dt-out|--modes|--vtk|--format")

# ---- parameters, expressions and --set ----------------------------------------------------
# param_cantilever.yaml is cantilever.yaml written with parameters: the same tip deflection;
# --set L=2 multiplies it by 8 (w = F L^3 / (3 E I)).
pkmfe_cli_test(solve.param_cantilever 0 ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml"
               STDOUT "tip u = [0, 0, -0.01905] m|8.355 8.355")
pkmfe_cli_test(solve.param_cantilever_set 0
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|L=2|--set|n=2*20"
               STDOUT "tip u = [0, 0, -0.1524] m")
pkmfe_cli_test(info.param_cantilever_set 0
               ARGS "info|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|n=10"
               STDOUT "beams 1 (10 elements)")
pkmfe_cli_test(bad.set_unknown 2 ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|Lx=2"
               STDERR "param_cantilever.yaml: --set Lx: unknown parameter 'Lx' (did you mean 'L'?)"
               ONE_LINE)
pkmfe_cli_test(bad.set_expression 2
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|L=2*"
               STDERR "param_cantilever.yaml: --set L=2*: expression '2*': Unexpected end of expression" ONE_LINE)
# An error in a --set value names the option as given (the value is not in the file); an error
# in a parameter's expression in the file names that parameter's line.
pkmfe_cli_test(bad.set_unknown_name 2
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|h=bb"
               STDERR "param_cantilever.yaml: --set h=bb: expected a number, got 'bb': unknown name 'bb' (did you mean 'b'?)"
               ONE_LINE)
pkmfe_cli_test(bad.set_not_finite 2
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|L=log(0)"
               STDERR "param_cantilever.yaml: --set L=log(0): expression 'log(0)': the value is not finite"
               ONE_LINE)
pkmfe_cli_test(bad.set_cycle 2 ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|b=h"
               STDERR "param_cantilever.yaml: --set b=h: expression 'h': the parameters depend on each other in a cycle: b -> h -> b"
               ONE_LINE)
pkmfe_cli_test(bad.optimize_refine_without_sweep 2
               ARGS "optimize|${PKMFE_EXAMPLES}/optimize_cantilever.yaml|--refine|2|--out|${PKMFE_CLI_OUT}/refine_bad"
               STDERR "optimize_cantilever.yaml: --refine 2: the file has no sweep grid to refine"
               ONE_LINE)
pkmfe_cli_test(bad.set_trailing_operator 2
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|L=b*+"
               STDERR "param_cantilever.yaml: --set L=b*+: expression 'b*+': Unexpected end of expression"
               ONE_LINE)
pkmfe_cli_test(bad.set_mechanism 2
               ARGS "sweep|${PKMFE_EXAMPLES}/mechanism_delta.yaml|--set|forearm_length=0.8*"
               STDERR "mechanism_delta.yaml: --set forearm_length=0.8*: expression '0.8*': Unexpected end of expression"
               ONE_LINE)
set(PKMFE_BAD_PARAMETERS
    "expression|7|parameters.h|expression 'b*2+': Unexpected end of expression"
    "unknown_name|6|parameters.b|expression 'Lx/100': unknown name 'Lx' (did you mean 'L'?)")
pkmfe_bad_input_tests(bad.parameters_ solve "parameters_" ${PKMFE_BAD_PARAMETERS})
pkmfe_cli_test(bad.set_form 2 ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|L"
               STDERR "--set: expected NAME=VALUE, got 'L'" ONE_LINE)
pkmfe_cli_test(bad.set_not_integer 2
               ARGS "solve|${PKMFE_EXAMPLES}/param_cantilever.yaml|--set|n=L*20.5"
               STDERR "param_cantilever.yaml:26: beams[0].elements: expression 'n': expected an integer, the value is 20.5"
               ONE_LINE)
# Repetition: the tripod's three legs from one template; its sway modes come in equal pairs.
pkmfe_cli_test(solve.tripod_repeat 0
               ARGS "solve|${PKMFE_EXAMPLES}/tripod_repeat.yaml|--out|${PKMFE_CLI_OUT}/tripod_repeat"
               STDOUT "31 nodes, 24 beam elements, 4 rigid bodies, 3 joints|mobility 0|modal: 8 modes (Hz): 133.3 133.3 167.4 372 391.3 391.3 612.2 612.2")
pkmfe_cli_test(info.tripod_repeat_set 0 ARGS "info|${PKMFE_EXAMPLES}/tripod_repeat.yaml|--set|H=0.6"
               STDOUT "mobility 0")
pkmfe_cli_test(bad.repeat_mask 2 ARGS "solve|${PKMFE_BAD}/repeat_mask.yaml"
               STDERR "repeat_mask.yaml:17: supports.rim: this restraint mask is not turned with the copy|(in copy 2 of 4 of repeat 'spoke', repeat[0].supports)"
               ONE_LINE)
foreach(sub solve simulate info sweep)
  pkmfe_cli_test(${sub}_set_help 0 ARGS "${sub}|--help" STDOUT "--set NAME=VALUE")
endforeach()

pkmfe_cli_test(version 0 ARGS "--version" STDOUT "pkmfe ${PROJECT_VERSION}")
pkmfe_cli_test(help 0 ARGS "--help" STDOUT "Examples:|pkmfe solve|Exit codes")
pkmfe_cli_test(solve_help 0 ARGS "solve|--help" STDOUT "--out|--format|--vtk|--modes|--threads")

# ---- bad input: exit 2, one line with file:line and the key ---------------------------------
# name|line|key|what (pkmfe_bad_input_tests)
set(PKMFE_BAD_CASES
    "malformed|9|yaml|malformed YAML"
    "version|1|pkmfe|unsupported format version 2"
    "unknown_key|10|beams[0].secton|did you mean 'section'"
    "missing_key|10|beams[0].material|missing required key 'material'"
    "wrong_type|3|materials.steel.E|expected a number"
    "nonpositive_E|3|materials.steel.E|must be positive"
    "nonpositive_G|3|materials.steel.G|must be positive"
    "nonpositive_rho|3|materials.steel.rho|must be positive"
    "nonpositive_A|5|sections.rod.A|must be positive"
    "nonpositive_I|5|sections.rod.Iz|must be positive"
    "nonpositive_J|5|sections.rod.J|must be positive"
    "nan|3|materials.steel.E|finite"
    "inf|8|nodes.b[1]|finite"
    "duplicate_name|8|nodes.a|duplicate node name"
    "unknown_material|10|beams[0].material|unknown material 'steal'"
    "unknown_section|10|beams[0].section|unknown section 'tube'"
    "unknown_node|15|loads[0].forces[0].node|unknown node or rigid body 'c'"
    "unknown_body|15|loads[0].forces[0].body|unknown rigid body 'platform'"
    "zero_length|10|beams[0].nodes|zero length"
    "joint_not_coincident|10|joints[0].nodes|do not coincide"
    "joint_axis_zero|10|joints[0].axis|zero length"
    "universal_parallel|10|joints[0].axes|parallel"
    "modes_zero|18|analysis.modal.modes|at least 1"
    "modes_too_many|18|analysis.modal.modes|independent dofs"
    "family|3|materials|unknown key")
pkmfe_bad_input_tests(bad. solve "" ${PKMFE_BAD_CASES})

# Bad transient blocks, through `pkmfe simulate` (the reader checks them for `solve` too).
set(PKMFE_BAD_TRANSIENT
    "bad_method|18|analysis.transient.method|unknown value 'idaa' (did you mean 'ida'?)"
    "negative_dt|19|analysis.transient.dt_out|must be positive"
    "dt_too_large|19|analysis.transient.dt_out|must not exceed t_end"
    "unknown_load|20|analysis.transient.loads[0].load|unknown load case 'tipp' (did you mean 'tip'?)"
    "unknown_key|19|analysis.transient.dampng|did you mean 'damping'"
    "unknown_output|20|analysis.transient.outputs[1]|unknown node or rigid body 'bb' (did you mean 'b'?)"
    "damping_ratio|19|analysis.transient.damping.modal|the damping ratio must be in"
    "bad_history|20|analysis.transient.loads[0].history.rampp|did you mean 'ramp'"
    "table_missing|20|analysis.transient.loads[0].history.table|cannot read table"
    "table_bad_row|20|analysis.transient.loads[0].history.table|transient_bad_row.csv:5: expected a finite factor, got 'one'"
    "no_t_end|18|analysis.transient.t_end|required (or --t-end)")
pkmfe_bad_input_tests(bad.transient_ simulate "transient_" ${PKMFE_BAD_TRANSIENT})
# Bad optimize blocks, through `pkmfe optimize` (docs/optimisation.md).
set(PKMFE_BAD_OPTIMIZE
    "unknown_parameter|17|optimize.variables.dd|unknown parameter 'dd' (did you mean 'd'?)"
    "inverted_bounds|17|optimize.variables.d|empty or inverted bounds"
    "integer|17|optimize.variables.n|is used where an integer is needed"
    "unknown_quantity|18|optimize.objectives[0].minimize|unknown quantity 'mas' (did you mean 'mass'?)"
    "not_computed|19|optimize.constraints[0].k_min|needs analysis.cartesian_stiffness"
    "bad_constraint|19|optimize.constraints[0].f1|got '=> 50'"
    "algorithm|19|optimize.algorithm.name|unknown algorithm 'psoo' (did you mean 'pso'?)"
    "population|19|optimize.algorithm.population|expected an integer in [5, 10000]"
    "nsga2_single|19|optimize.algorithm.name|nsga2 is for several objectives"
    "unknown_key|19|optimize.generations|unknown key"
    "missing|1|optimize|missing"
    "volume_no_sweep|8|optimize.objectives[0].maximize|'workspace_volume' is a global index of a sweep: needs a 'sweep' grid"
    "weight|10|optimize.objectives[0].maximize.gdi|the weight 'w_dd' is no number and no parameter of the file (did you mean 'w_d'?)")
pkmfe_bad_input_tests(bad.optimize_ optimize "optimize_" ${PKMFE_BAD_OPTIMIZE})
# The other commands read a file with an optimize block at its nominal parameters.
pkmfe_cli_test(solve.optimize_example 0 ARGS "solve|${PKMFE_EXAMPLES}/optimize_cantilever.yaml"
               STDOUT "modal: 2 modes")
# Bad trajectories and trajectory keys (family files), through `pkmfe simulate`.
set(PKMFE_BAD_TRAJECTORY
    "unknown_type|5|trajectory.type|unknown value 'lien' (did you mean 'line'?)"
    "unknown_key|8|analysis.transient.settle_windw|did you mean 'settle_window'"
    "t_end|9|analysis.transient.t_end|not allowed with a trajectory: the simulated time is the move (0.221 s) plus settle_window"
    "explicit|13|trajectory|'trajectory' belongs to a family file"
    "unreachable|6|trajectory.to|the end pose (t = 1.02 s: position [0.9, 0, -0.7] m, rotation_z 0 rad) is unreachable: leg1"
    "update_tolerance|9|analysis.transient.update_tolerance|must not be negative, got -1.0e-5")
pkmfe_bad_input_tests(bad.trajectory_ simulate "trajectory_" ${PKMFE_BAD_TRAJECTORY})
# No transient block and no --t-end; a --dt-out larger than the file's t_end; too many modes.
pkmfe_cli_test(bad.simulate_no_transient 2 ARGS "simulate|${PKMFE_EXAMPLES}/cantilever.yaml"
               STDERR "cantilever.yaml: analysis.transient: the model has no transient analysis"
               ONE_LINE)
pkmfe_cli_test(bad.simulate_dt_out 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--dt-out|5"
               STDERR "cantilever_step.yaml: --dt-out: must not exceed t_end" ONE_LINE)
pkmfe_cli_test(bad.simulate_modes 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_release.yaml|--modes|500"
               STDERR "cantilever_release.yaml: --modes: 500 modes requested" ONE_LINE)
pkmfe_cli_test(bad.simulate_method 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--method|newmark"
               STDERR "--method")
pkmfe_cli_test(bad.simulate_vtk_needs_out 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--vtk" STDERR "--out")

# A mechanism: exit 1, naming the free directions in model terms, then their largest
# components on an indented second line.
pkmfe_cli_test(bad.mechanism 1 ARGS "solve|${PKMFE_BAD}/mechanism.yaml"
               STDERR "mechanism.yaml: the model is a mechanism, mobility 1: [1] joint hinge turns freely|beam arm rotates rigidly about axis (0, 0, 1) through (0, 0, 0)|    [1] joint hinge rot1 (1.00)")
pkmfe_cli_test(info.mechanism 0 ARGS "info|${PKMFE_BAD}/mechanism.yaml"
               STDOUT "  mobility 1: [1] joint hinge turns freely|\n    [1] joint hinge rot1 (1.00)")
# A file that does not exist, a directory instead of a file.
pkmfe_cli_test(bad.no_such_file 2 ARGS "solve|${PKMFE_BAD}/no_such_file.yaml"
               STDERR "no_such_file.yaml: cannot read model file" ONE_LINE)
pkmfe_cli_test(bad.directory 2 ARGS "info|${PKMFE_BAD}" STDERR "is a directory" ONE_LINE)
# An output directory that cannot be created (its parent is a regular file).
pkmfe_cli_test(bad.output_dir 2
               ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml|--out|${PKMFE_EXAMPLES}/cantilever.yaml/out"
               STDERR "cantilever.yaml/out: cannot create output directory" ONE_LINE)
# Bad options.
pkmfe_cli_test(bad.format 2
               ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml|--out|${PKMFE_CLI_OUT}/x|--format|xml"
               STDERR "--format")
pkmfe_cli_test(bad.modes_option 2
               ARGS "solve|${PKMFE_EXAMPLES}/cantilever.yaml|--modes|1000"
               STDERR "--modes: 1000 modes requested" ONE_LINE)
pkmfe_cli_test(bad.no_subcommand 2 ARGS "" STDERR "subcommand")

# ---- mechanism files (docs/model-format.md "Mechanism files") ---------------------------------
set(PKMFE_MECH ${PKMFE_EXAMPLES}/mechanism_3rps.yaml)
pkmfe_cli_test(solve.mechanism_3rps 0
               ARGS "solve|${PKMFE_MECH}|--out|${PKMFE_CLI_OUT}/mechanism_3rps"
               STDOUT "mobility 0|modal: 6 modes")
pkmfe_cli_test(info.mechanism_3rps 0 ARGS "info|${PKMFE_MECH}"
               STDOUT "mechanism: platform 'platform', task [z, rx, ry], actuated [p1, p2, p3]|rigid mobility: 3 with the actuators free (task 3, idle 0), 0 with the actuators locked")
pkmfe_cli_test(sweep.mechanism_3rps 0
               ARGS "sweep|${PKMFE_MECH}|--out|${PKMFE_CLI_OUT}/mechanism_3rps_sweep|--threads|2")
pkmfe_cli_test(bad.mechanism_unreachable 2 ARGS "solve|${PKMFE_BAD}/mechanism_unreachable.yaml"
               STDERR "mechanism_unreachable.yaml:83: pose: unreachable: joint 'p1' at" ONE_LINE)
pkmfe_cli_test(bad.mechanism_unknown_joint 2 ARGS "solve|${PKMFE_BAD}/mechanism_unknown_joint.yaml"
               STDERR "mechanism_unknown_joint.yaml:79: mechanism.actuated[2]: no joint 'p33'" ONE_LINE)
pkmfe_cli_test(bad.mechanism_task 2 ARGS "info|${PKMFE_BAD}/mechanism_task.yaml"
               STDERR "mechanism_task.yaml:77: mechanism: mechanism.task: 'x' is not a freedom of the platform" ONE_LINE)
# The Delta family's robot as a mechanism file (parameters, repeat): solve, info, a sweep over
# the family example's grid (every pose reachable) and a move along a trajectory.
set(PKMFE_MECH_DELTA ${PKMFE_EXAMPLES}/mechanism_delta.yaml)
pkmfe_cli_test(solve.mechanism_delta 0
               ARGS "solve|${PKMFE_MECH_DELTA}|--out|${PKMFE_CLI_OUT}/mechanism_delta"
               STDOUT "45 nodes, 21 beam elements, 5 rigid bodies, 15 joints|mobility 0|modal: 6 modes (Hz): 68.24 70.21 102.3 104.5 106 106.1")
pkmfe_cli_test(info.mechanism_delta 0 ARGS "info|${PKMFE_MECH_DELTA}"
               STDOUT "task [x, y, z], actuated [leg1.R1, leg2.R1, leg3.R1]|rigid mobility: 3 with the actuators free (task 3, idle 0), 0 with the actuators locked")
pkmfe_cli_test(sweep.mechanism_delta 0
               ARGS "sweep|${PKMFE_MECH_DELTA}|--out|${PKMFE_CLI_OUT}/mechanism_delta_sweep|--threads|2"
               STDOUT "75 poses (75 reachable, 0 singular, 0 failed)|Omega_1 (mean f1 over reachable cells, Ch.5 eq 51): 68.402 Hz")
pkmfe_cli_test(simulate.mechanism_delta_move 0
               ARGS "simulate|${PKMFE_EXAMPLES}/mechanism_delta_move.yaml|--out|${PKMFE_CLI_OUT}/mechanism_delta_move"
               STDOUT "line from [0, 0, -0.8] to [0.1, 0, -0.8]|platform: peak deviation 5.776e-05 m at t = 0.024 s (during the move)")
# Bad mechanism files: names, task, actuators, the written assembly, unreachable poses and
# trajectory poses (exit 2, the line of the key).
set(PKMFE_BAD_MECHANISM
    "unknown_body|77|mechanism.platform|no rigid body 'platfrom' (did you mean 'platform'?)"
    "unknown_point|78|mechanism.point|no node 'platform_centre'"
    "unknown_limit|80|mechanism.limits.p4|no joint 'p4' (did you mean 'p1'?)"
    "task_short|77|mechanism|mechanism.task: the platform has 3 freedoms but the task lists 2: it can also move in ry"
    "actuator_idle|83|mechanism|mechanism.actuated: joint 'swing' does not control the platform (it moves while the platform stands still)"
    "actuators_free|77|mechanism|mechanism.actuated: with the 2 actuators locked the platform can still move: the task has 3 coordinates"
    "not_assembled|77|mechanism|joint 's1': the written configuration is not assembled (residual -1.3e-09 m)"
    "far|94|pose|unreachable: no convergence beyond"
    "trajectory_end|95|trajectory.to|the end pose (t = 1.02 s: position [0.9, 0, -0.8] m, rotation_z 0 rad) is unreachable: no convergence"
    "trajectory_mid|95|trajectory|the pose at t = 0.43 s (position [-0.3518, 0.4392, -0.8] m, rotation_z 0 rad) is unreachable: joint 'leg1.R1' at 1.14898 rad is outside its limits")
pkmfe_bad_input_tests(bad.mechanism_ simulate "mechanism_" ${PKMFE_BAD_MECHANISM})
# ---- pkmfe sweep ------------------------------------------------------------------------------
# A sweep needs a family file with a grid: an explicit model, or a family file without 'sweep:',
# is an input error naming the file.
pkmfe_cli_test(sweep.explicit_model 2
               ARGS "sweep|${PKMFE_EXAMPLES}/cantilever.yaml|--out|${PKMFE_CLI_OUT}/sweep_explicit"
               STDERR "${PKMFE_EXAMPLES}/cantilever.yaml: pkmfe sweep needs a family file|use pkmfe solve"
               ONE_LINE)
pkmfe_cli_test(sweep.family_without_grid 2
               ARGS "sweep|${PKMFE_EXAMPLES}/schonflies_home.yaml|--out|${PKMFE_CLI_OUT}/sweep_home"
               STDERR "${PKMFE_EXAMPLES}/schonflies_home.yaml: sweep: the family file has no 'sweep:' grid"
               ONE_LINE)
pkmfe_cli_test(sweep.bad_images 2
               ARGS "sweep|${PKMFE_EXAMPLES}/schonflies_sweep.yaml|--images|jpeg" STDERR "--images")
pkmfe_cli_test(sweep.bad_max_poses 2
               ARGS "sweep|${PKMFE_EXAMPLES}/schonflies_sweep.yaml|--max-poses|0" STDERR "--max-poses")
pkmfe_cli_test(sweep_help 0 ARGS "sweep|--help"
               STDOUT "--resume|--max-poses|--images|time-sliced batch jobs")
# The Delta, planar 3-RRR, H4 and 6-PUS families: solve at the example's pose, and a sweep over
# each example's small grid (every pose reachable and solved).
foreach(ex_n delta:75 rrr3_planar:75 h4:81 pus6:27)
  string(REPLACE ":" ";" ex_n ${ex_n})
  list(GET ex_n 0 ex)
  list(GET ex_n 1 n)
  pkmfe_cli_test(solve.${ex} 0 ARGS "solve|${PKMFE_EXAMPLES}/${ex}.yaml"
                 STDOUT "mobility 0|modal: 6 modes|static 'fx_1000N': platform u")
  pkmfe_cli_test(sweep.${ex} 0
                 ARGS "sweep|${PKMFE_EXAMPLES}/${ex}.yaml|--out|${PKMFE_CLI_OUT}/sweep_${ex}|--images|svg|--threads|2"
                 STDOUT "${n} poses (${n} reachable, 0 singular, 0 failed)|Omega_1")
endforeach()
# The Gruebler-Kutzbach count against the rank (docs/indices.md, "Mobility count"): the planar
# four-bar is overconstrained in space, the 6-PUS family is not.
pkmfe_cli_test(info.four_bar_mobility_count 0 ARGS "info|${PKMFE_EXAMPLES}/four_bar.yaml"
               STDOUT "Gruebler-Kutzbach M = 6(n - j - 1) + sum f = 6(4 - 4 - 1) + 4 = -2|planar form 3(n - j - 1) + sum f = 1|rank of the 20 joint constraint rows: 17, mobility 1: 3 redundant constraints (overconstrained), dependent rows: joint '")
pkmfe_cli_test(info.pus6_mobility_count 0 ARGS "info|${PKMFE_EXAMPLES}/pus6.yaml"
               STDOUT "6(14 - 18 - 1) + 36 = 6|mobility 6 (equal: no redundant constraint)")
pkmfe_cli_test(info.rrr3_planar_butterfly 0 ARGS "info|${PKMFE_EXAMPLES}/rrr3_planar_butterfly.yaml"
               STDOUT "trajectory ida, move 5 s + settle window 0.2 s (pkmfe simulate)")
pkmfe_cli_test(bad.delta_rotated 2
               ARGS "solve|${CMAKE_CURRENT_SOURCE_DIR}/bad/delta_rotated.yaml"
               STDERR "delta_rotated.yaml:|platform rotated: a Delta platform only translates"
               ONE_LINE)
# Ch.3's 4- and 3-legged UPS manipulators and Ch.12's redundant planar 2-dof PKM: solve at the
# example's pose, and a sweep over each example's small grid (every pose reachable and solved).
foreach(ex_n ups4:75 ups3:75 planar_2dof_redundant:81)
  string(REPLACE ":" ";" ex_n ${ex_n})
  list(GET ex_n 0 ex)
  list(GET ex_n 1 n)
  pkmfe_cli_test(solve.${ex} 0 ARGS "solve|${PKMFE_EXAMPLES}/${ex}.yaml"
                 STDOUT "mobility 0|modal: 6 modes|static 'fx_1000N': platform u")
  pkmfe_cli_test(sweep.${ex} 0
                 ARGS "sweep|${PKMFE_EXAMPLES}/${ex}.yaml|--out|${PKMFE_CLI_OUT}/sweep_${ex}|--images|svg|--threads|2"
                 STDOUT "${n} poses (${n} reachable, 0 singular, 0 failed)|Omega_1")
endforeach()
pkmfe_cli_test(sweep.svg_only 0
               ARGS "-q|sweep|${PKMFE_EXAMPLES}/schonflies_sweep.yaml|--out|${PKMFE_CLI_OUT}/sweep_svg|--images|svg|--threads|2")

# ---- VTK files parsed back with a real XML parser and compared with results.json -------------
find_package(Python3 COMPONENTS Interpreter)
# pkmfe_python_test(NAME SCRIPT [LABELS l...] [TIMEOUT s] [SKIP_RETURN_CODE c] ARGS a...): the
# test cli.NAME runs `python3 SCRIPT a...` (SCRIPT in this directory), labels cli and LABELS.
function(pkmfe_python_test name script)
  cmake_parse_arguments(T "" "TIMEOUT;SKIP_RETURN_CODE" "LABELS;ARGS" ${ARGN})
  add_test(NAME cli.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${T_ARGS})
  set(labels cli ${T_LABELS})
  set_tests_properties(cli.${name} PROPERTIES LABELS "${labels}")
  if(T_TIMEOUT)
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_SKIP_RETURN_CODE)
    set_tests_properties(cli.${name} PROPERTIES SKIP_RETURN_CODE ${T_SKIP_RETURN_CODE})
  endif()
endfunction()
if(Python3_Interpreter_FOUND)
  set(PKMFE_EXE $<TARGET_FILE:pkmfe_cli>)
  foreach(ex cantilever tripod_3rps)
    pkmfe_python_test(vtk.${ex} check_vtk.py LABELS vtk
                      ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/${ex}.yaml ${PKMFE_CLI_OUT}/vtk_${ex})
  endforeach()
  # The transient files of both examples, parsed back, and the physics of the responses.
  foreach(ex cantilever_step cantilever_release)
    pkmfe_python_test(transient.${ex} check_transient.py
                      ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/${ex}.yaml ${PKMFE_CLI_OUT}/transient_${ex})
  endforeach()
  # The trajectory response's files parsed back, its summary recomputed from the record.
  foreach(case "short|unsettled" "settled|settled")
    string(REPLACE "|" ";" f "${case}")
    list(GET f 0 name)
    list(GET f 1 expect)
    pkmfe_python_test(trajectory.${name} check_trajectory.py
                      ARGS ${PKMFE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/schonflies_move_${name}.yaml
                           ${PKMFE_CLI_OUT}/trajectory_${name} ${expect})
  endforeach()
  # Mechanism files sweep and simulate as the family they rewrite; meta.parameters in the sweep
  # JSON and the simulate results.json.
  pkmfe_python_test(mechanism_files check_mechanism_files.py TIMEOUT 600
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES} ${PKMFE_CLI_OUT}/mechanism_files)
  # meta.parameters and --set through the binary: the tip deflection follows w ~ L^3, I ~ h^3.
  pkmfe_python_test(parameters check_params.py
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES} ${PKMFE_CLI_OUT}/parameters)
  pkmfe_python_test(results_csv check_csv.py
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/tripod_3rps.yaml ${PKMFE_CLI_OUT}/csv_tripod)
  # Kinematic indices in results.json and in the sweep's CSV, JSON and maps (docs/indices.md).
  pkmfe_python_test(kinematics check_kinematics.py
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/schonflies_home.yaml
                         ${CMAKE_CURRENT_SOURCE_DIR}/stewart_sweep_small.yaml
                         ${PKMFE_CLI_OUT}/kinematics)
  # Interrupted (--max-poses, SIGINT, SIGTERM, SIGKILL) and resumed sweeps equal one run.
  # pkmfe optimize: the closed-form optimum, threads, time slices, SIGINT and --resume.
  pkmfe_python_test(optimize check_optimize.py TIMEOUT 600
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/optimize_cantilever.yaml
                         ${PKMFE_CLI_OUT}/optimize)
  # The design studies of docs/optimisation.md (Studies) on a tiny budget (population 8, one
  # generation): optimize.json's keys, the front, best.yaml reproducing the objective.
  pkmfe_python_test(optimize_study.schonflies check_optimize_study.py TIMEOUT 120
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/optimize_schonflies.yaml
                         ${PKMFE_CLI_OUT}/optimize_study_schonflies nsga2)
  pkmfe_python_test(optimize_study.h4 check_optimize_study.py TIMEOUT 120
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/optimize_h4.yaml
                         ${PKMFE_CLI_OUT}/optimize_study_h4 sga)
  # The Ch.20 studies of Tables 1 and 3 (workspace volume, mixed index) on a tiny budget: the
  # volume against the reachable poses of `pkmfe sweep best.yaml`, eq 36 recomputed.
  pkmfe_python_test(optimize_study.h4_ch20 check_optimize_h4_ch20.py TIMEOUT 300
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES} ${PKMFE_CLI_OUT}/optimize_study_h4_ch20)
  # `mpirun -np 2` and `-np 3 pkmfe optimize` give the threaded run's optimize.json (MPI builds).
  if(PKMFE_MPI AND MPIEXEC_EXECUTABLE AND EXISTS "${MPIEXEC_EXECUTABLE}")
    pkmfe_python_test(optimize_mpi check_mpi.py TIMEOUT 600 LABELS mpi
                      ARGS ${PKMFE_EXE} ${MPIEXEC_EXECUTABLE}
                           ${PKMFE_EXAMPLES}/optimize_cantilever.yaml ${PKMFE_CLI_OUT}/optimize_mpi)
    # `mpirun -np 2` and `-np 3 pkmfe sweep` give the one-process run's files byte for byte,
    # sliced, interrupted and resumed; errors reported once, without a hang.
    pkmfe_python_test(sweep_mpi check_sweep_mpi.py TIMEOUT 600 LABELS mpi
                      ARGS ${PKMFE_EXE} ${MPIEXEC_EXECUTABLE}
                           ${PKMFE_EXAMPLES}/schonflies_sweep.yaml ${PKMFE_CLI_OUT}/sweep_mpi)
  endif()
  pkmfe_python_test(sweep_resume check_sweep_resume.py TIMEOUT 600
                    ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES}/schonflies_sweep.yaml
                         ${PKMFE_CLI_OUT}/sweep_resume)
  # The sweep uses analysis.modal.shift as `pkmfe solve` does (same frequencies; a shift above
  # the lowest eigenvalue refused by both).
  pkmfe_python_test(sweep_shift check_sweep_shift.py
                    ARGS ${PKMFE_EXE} ${CMAKE_CURRENT_SOURCE_DIR} ${PKMFE_CLI_OUT}/sweep_shift)
  # No wrong answer with exit 0, no lost work, no file outside --out (check_reliability.py).
  foreach(case names no_success options lock partial temporaries schedule)
    pkmfe_python_test(reliability.${case} check_reliability.py TIMEOUT 600
                      ARGS ${PKMFE_EXE} ${PKMFE_EXAMPLES} ${PKMFE_CLI_OUT}/reliability_${case} ${case})
  endforeach()
  # One analysis fails after another succeeded: what succeeded is written, the failure is in
  # results.json and on stderr, exit 1 (check_outcomes.py).
  pkmfe_python_test(outcomes.modal_fails check_outcomes.py
                    ARGS ${PKMFE_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/outcomes
                         ${PKMFE_CLI_OUT}/outcomes modal_fails)
  # The JSON Schema accepts every example (skipped when python3 lacks jsonschema or yaml).
  pkmfe_python_test(schema check_schema.py SKIP_RETURN_CODE 77
                    ARGS ${PROJECT_SOURCE_DIR}/docs/schema/pkmfe-model.schema.json
                         ${PKMFE_EXAMPLES} ${PKMFE_BAD})
endif()

# ---- input reliability: bounded, range-checked input (docs/reliability.md) -------------
# Only regular files of at most 4 MiB are read as model files.
pkmfe_cli_test(input.not_regular 2 ARGS "info|/dev/zero"
               STDERR "/dev/zero: cannot read model file: not a regular file" ONE_LINE)
set(PKMFE_TOO_LARGE ${CMAKE_CURRENT_BINARY_DIR}/too_large.yaml)
if(NOT EXISTS ${PKMFE_TOO_LARGE})
  string(REPEAT "# padding padding padding padding padding padding padding padding padding\n"
         70000 padding)
  file(WRITE ${PKMFE_TOO_LARGE} "pkmfe: 1\n${padding}")
endif()
pkmfe_cli_test(input.too_large 2 ARGS "info|${PKMFE_TOO_LARGE}"
               STDERR "too_large.yaml: 5180009 bytes, larger than the 4 MiB (4194304 bytes) limit for model files"
               ONE_LINE)
# Counts computed from doubles are compared with their limits before any conversion.
pkmfe_cli_test(input.output_count_option 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--t-end|1e12|--dt-out|1e-9"
               STDERR "cantilever_step.yaml: --dt-out: t_end / dt_out = 1e+12 s / 1e-09 s gives 1e+21 output times (at most 1000000)"
               ONE_LINE)
pkmfe_cli_test(input.t_end_option 2 ARGS "simulate|${PKMFE_EXAMPLES}/cantilever.yaml|--t-end|1e12"
               STDERR "cantilever.yaml: --t-end: the simulated time 1e+12 s is longer than the maximum of 1e+06 s"
               ONE_LINE)
set(PKMFE_INPUT_CASES
    "transient_output_count|19|analysis.transient.dt_out|t_end / dt_out = 1e+300 s / 1e-300 s gives inf output times (at most 1000000)"
    "transient_t_end_max|18|analysis.transient.t_end|the simulated time 1e+12 s is longer than the maximum of 1e+06 s")
pkmfe_bad_input_tests(input. simulate "" ${PKMFE_INPUT_CASES})
# Clear messages: too deep a nesting, a coordinate or a number out of range, hexadecimal numbers.
set(PKMFE_INPUT_MESSAGES
    "deep_nesting|3|yaml|the nesting is too deep: lists and maps more than 500 levels inside each other"
    "node_out_of_range|8|nodes.b[0]|coordinate 1e+308 m is out of range: coordinates must be within 1e+06 m of the origin"
    "subnormal_E|3|materials.steel.E|is too small: 1e-310 is a subnormal number"
    "hex_number|3|materials.steel.E|expected a decimal number, got '0x1p40' (hexadecimal numbers are not accepted)"
    "transient_table_hex|20|analysis.transient.loads[0].history.table|transient_hex.csv:3: expected a finite time, got '0x1p-4' (hexadecimal numbers are not accepted)")
pkmfe_bad_input_tests(input. info "" ${PKMFE_INPUT_MESSAGES})
# A UTF-8 byte order mark at the start of a table is skipped.
pkmfe_cli_test(input.table_bom 0 ARGS "info|${PKMFE_BAD}/transient_table_bom.yaml"
               STDOUT "transient ida to 0.5 s, 1 loads")
# Warnings, exit 0: nothing to solve; E in MPa; coordinates in mm.
pkmfe_cli_test(input.no_analysis 0 ARGS "solve|${PKMFE_BAD}/no_analysis.yaml"
               STDERR "no_analysis.yaml:1: analysis: nothing to solve: the file has no analysis block")
pkmfe_cli_test(input.units_mpa 0 ARGS "info|${PKMFE_BAD}/units_mpa.yaml"
               STDERR "units_mpa.yaml:3: materials.steel.E: E = 210000 Pa with rho = 7850 kg/m^3: did you give MPa? SI units are Pa")
pkmfe_cli_test(input.units_mm 0 ARGS "info|${PKMFE_BAD}/units_mm.yaml"
               STDERR "units_mm.yaml:8: nodes.b[0]: coordinate 1000 m: did you give mm? SI units are m")
# Number options: a short message (not DBL_MAX's 309 digits), no NaN taken as "not given".
pkmfe_cli_test(input.option_negative 2
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--t-end|-1"
               STDERR "--t-end: must be positive, got '-1'")
pkmfe_cli_test(input.option_nan 2 ARGS "simulate|${PKMFE_EXAMPLES}/cantilever_step.yaml|--t-end|nan"
               STDERR "--t-end: expected a finite decimal number, got 'nan'")
pkmfe_cli_test(input.option_threads 2 ARGS "sweep|${PKMFE_EXAMPLES}/schonflies_sweep.yaml|--threads|-1"
               STDERR "--threads: must not be negative, got '-1'")
# A table with lone carriage returns as line ends: an error names and quotes its own line.
pkmfe_cli_test(input.table_cr 2 ARGS "info|${PKMFE_BAD}/transient_table_cr.yaml"
               STDERR "transient_cr.csv:4: expected a finite factor, got 'one'" ONE_LINE)
# ---- numerics: results that lost their digits are refused, never printed as fine ------------
set(PKMFE_NUMERICS ${CMAKE_CURRENT_SOURCE_DIR}/numerics)
# A 1 m cantilever in 5000 elements (tip deflection 2.7 % off): exit 1 naming the result,
# the estimate and the over-refined beam.
pkmfe_cli_test(numerics.ill_conditioned_refused 1
               ARGS "solve|${PKMFE_NUMERICS}/cantilever_5000_elements.yaml"
               STDERR "static load case 'tip_load': the static displacements are not reliable|estimated relative error|beam 'beam'")
# A 1e-9 m element next to 1 m ones: an input error naming the beam and its length (exit 2).
pkmfe_cli_test(numerics.nanometre_element 2 ARGS "solve|${PKMFE_NUMERICS}/nanometre_element.yaml"
               STDERR "beam 'stub': element 0 is 1e-09 m long")
pkmfe_cli_test(numerics.nanometre_element_info 2
               ARGS "info|${PKMFE_NUMERICS}/nanometre_element.yaml" STDERR "beam 'stub'")
# A 1e300 N load: non-finite results are an error (exit 1), not printed.
pkmfe_cli_test(numerics.huge_load 1 ARGS "solve|${PKMFE_NUMERICS}/huge_load.yaml"
               STDERR "static load case 'tip_load'|not finite")
# ---- outcomes: no wrong answer with exit 0 -------------------------------------------------
set(PKMFE_OUTCOMES ${CMAKE_CURRENT_SOURCE_DIR}/outcomes)
# The summary says which analysis failed; the static result is still printed.
pkmfe_cli_test(outcomes.modal_fails_summary 1 ARGS "solve|${PKMFE_OUTCOMES}/modal_fails.yaml"
               STDOUT "static 'tip_load': tip u = [0, 0, -0.01905] m|cartesian stiffness at node tip|modal: failed (not_positive_definite)"
               STDERR "pkmfe: error: |modal_fails.yaml: modal analysis: K - sigma M is not positive definite (sigma = 10000)")
# Every reachable pose of a sweep fails (an ill-conditioned stiffness, not a singularity):
# the files are written, exit 1.
pkmfe_cli_test(outcomes.sweep_all_failed 1
               ARGS "sweep|${PKMFE_OUTCOMES}/sweep_ill_conditioned.yaml|--out|${PKMFE_CLI_OUT}/sweep_all_failed|-q"
               STDERR "sweep: all 2 reachable poses failed (first: cartesian stiffness: the Cartesian stiffness at platform is not reliable: the stiffness matrix is ill-conditioned")
# A family file with nothing to solve warns like a structure file.
pkmfe_cli_test(input.family_no_analysis 0 ARGS "solve|${PKMFE_BAD}/family_no_analysis.yaml"
               STDERR "family_no_analysis.yaml:2: analysis: nothing to solve: the family file has no analysis block")
# A 1e4 s undamped simulation of the cantilever: IDA's error test fails at its first step, at
# t = 0; refused with exit 1 naming the time, never an exit 0 with truncated histories.
pkmfe_cli_test(outcomes.simulate_long 1
               ARGS "simulate|${PKMFE_EXAMPLES}/cantilever.yaml|--t-end|1e4|-q"
               STDERR "transient analysis: transient: ida failed at t = 0 s")
# Two tables named t.csv in two folders, the second with a bad row: the error names the second
# table and quotes its own line, never the other file's.
pkmfe_cli_test(input.table_two_files 2 ARGS "info|${PKMFE_BAD}/transient_two_tables.yaml"
               STDERR "transient_two_tables.yaml:25: analysis.transient.loads[1].history.table: |/two_tables/bad/t.csv:5: expected a finite factor, got 'one'"
               ONE_LINE)
# More than 600,000 beam elements (about 10 kB each in a solve): refused with the estimate.
pkmfe_cli_test(input.too_many_elements 2 ARGS "info|${PKMFE_BAD}/too_many_elements.yaml"
               STDERR "too_many_elements.yaml:132: beams[60].elements: more than 600000 beam elements in the model (a solve needs about 10 kB per element: at least 610000 elements need about 6 GB"
               ONE_LINE)
