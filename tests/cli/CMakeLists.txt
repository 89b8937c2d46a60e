# The command line as a user meets it: exit codes, messages, golden outputs.
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(segway ${PROJECT_SOURCE_DIR}/rules/segway.fuzzy)

# fuzzc_cli_test(NAME EXIT code [STDIN file] [STDERR regex] [STDOUT regex] [STDOUT_FILE file REFRESH text] COMMAND args...)
function(fuzzc_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "EXIT;STDIN;STDERR;STDOUT;STDOUT_FILE;REFRESH;WORKDIR" "COMMAND")
  if(NOT T_WORKDIR)
    set(T_WORKDIR ${PROJECT_SOURCE_DIR})
  endif()
  file(MAKE_DIRECTORY ${T_WORKDIR})
  set(defines -DEXIT=${T_EXIT})
  foreach(option STDIN STDERR STDOUT STDOUT_FILE REFRESH)
    if(DEFINED T_${option})
      # A ';' would split the value into two arguments (and the check would stop at it): run_cli.cmake puts it back.
      string(REPLACE ";" "<semicolon>" value "${T_${option}}")
      list(APPEND defines "-D${option}=${value}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/run_cli.cmake -- ${T_COMMAND}
           WORKING_DIRECTORY ${T_WORKDIR})
endfunction()

fuzzc_cli_test(golden_map EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway_map.csv
  REFRESH "build/dsl/fuzzc/fuzzc eval rules/segway.fuzzy --csv tests/golden/segway_points.csv > tests/golden/segway_map.csv"
  COMMAND $<TARGET_FILE:fuzzc> eval rules/segway.fuzzy --csv tests/golden/segway_points.csv)

fuzzc_cli_test(eval_any_column_order EXIT 0
  STDOUT "^phi3,phi3_dot,vel_right,vel_left,curv,e_right,e_left\n0.0055,0,0,0,0,6,6\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/reordered.csv)
fuzzc_cli_test(eval_missing_column EXIT 1
  STDERR "missing_column.csv:1: error: no column 'curv' in the header"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/missing_column.csv)
fuzzc_cli_test(eval_non_numeric EXIT 1
  STDERR "non_numeric.csv:3: error: column 'phi3_dot': 'fast' is not a number"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/non_numeric.csv)
fuzzc_cli_test(eval_ragged_row EXIT 1
  STDERR "ragged.csv:4: error: row has 4 fields but the header has 5"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv ${data}/ragged.csv)
fuzzc_cli_test(check_folder EXIT 1 STDERR "^tests: error: is a folder, not a file\n" COMMAND $<TARGET_FILE:fuzzc> check tests)
fuzzc_cli_test(eval_no_such_rules EXIT 1 STDERR "^nowhere.fuzzy: error: cannot open file\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval nowhere.fuzzy --csv ${data}/reordered.csv)
fuzzc_cli_test(eval_no_such_csv EXIT 1
  STDERR "nowhere.csv: error: cannot open file"
  COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --csv nowhere.csv)
fuzzc_cli_test(eval_broken_rules EXIT 1
  STDERR "unknown_term.fuzzy:6:9: error: input 'a' has no term 'Z'; its terms are N and P\n    6 \\| if a is Z then y is lo\n      \\|         \\^"
  COMMAND $<TARGET_FILE:fuzzc> eval tests/dsl/cases/bad/unknown_term.fuzzy --csv ${data}/reordered.csv)

# fuzzylite files, read by extension. The expected numbers are fuzzylite's own
# (`fuzzylite -i FILE.fll -of fld -d IN.fld -decimals 17` on the same rows).
set(fuzzylite_examples /usr/share/doc/fuzzylite/examples)
fuzzc_cli_test(eval_fll EXIT 0
  STDOUT "^Ambient,Power\n0.25,0.7499999999999997\n0.6,0.39516129032258\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval ${fuzzylite_examples}/mamdani/SimpleDimmer.fll --csv ${data}/ambient.csv)
# Rows run in order on one state: at 0 and 10 no rule concludes outputFx, which
# keeps its last value (lock-previous); at 0, sin(x)/x is NaN although its rule fired.
fuzzc_cli_test(eval_fll_rows_in_order EXIT 0
  STDOUT "^inputX,outputFx,trueFx,diffFx\n1,0.84,0.8414709848078965,0.001470984807896536\n0,0.84,nan,nan\n10,0.84,-0.05440211108893698,0.894402111088937\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval ${fuzzylite_examples}/takagi-sugeno/approximation.fll --csv ${data}/approximation_rows.csv)
fuzzc_cli_test(check_fll_shared_variable_name EXIT 1
  STDERR "duplicate_variable.fll:5:17: error: a variable named 'a' is already declared\n.*duplicate_variable.fll:3:16: note: first declared here\n +3 [|] InputVariable: a\n +[|]                []^]"
  COMMAND $<TARGET_FILE:fuzzc> check tests/dsl/cases/fll_bad/duplicate_variable.fll)
# An output declared before the input whose Function names it exports in that order, which fuzzylite reads.
fuzzc_cli_test(export_fll_formula_order EXIT 0
  STDOUT "^# Exported by fuzzc from [^\n]*output_before_input.fll.\nEngine: outfirst\nOutputVariable: y\n.*InputVariable: a\n.*term: f Function y [*] 0.1 [+] x\nRuleBlock: rb\n"
  COMMAND $<TARGET_FILE:fuzzc> export tests/dsl/cases/fll_good/output_before_input.fll --to fll -o -)
fuzzc_cli_test(eval_fll_broken EXIT 1
  STDERR "mamdani_without_implication.fll:15:24: error: output 'y' is defuzzified by Centroid, so this rule block needs an implication \\(it has none\\)\n   15 \\|   rule: if a is L then y is L\n      \\|                        \\^"
  COMMAND $<TARGET_FILE:fuzzc> eval tests/dsl/cases/fll_bad/mamdani_without_implication.fll --csv ${data}/ambient.csv)

# fuzzc import: goldens (reviewed), the result is fmt-canonical, and it reads back to the same outputs.
foreach(example mamdani/Laundry takagi-sugeno/approximation)
  get_filename_component(stem ${example} NAME)
  fuzzc_cli_test(golden_import_${stem} EXIT 0
    STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/${stem}.fuzzy
    REFRESH "build/dsl/fuzzc/fuzzc import ${fuzzylite_examples}/${example}.fll -o tests/golden/${stem}.fuzzy"
    COMMAND $<TARGET_FILE:fuzzc> import ${fuzzylite_examples}/${example}.fll)
  fuzzc_cli_test(golden_import_${stem}_is_formatted EXIT 0 COMMAND $<TARGET_FILE:fuzzc> fmt --check tests/golden/${stem}.fuzzy)
endforeach()
fuzzc_cli_test(eval_imported EXIT 0
  STDOUT "^inputX,outputFx,trueFx,diffFx\n1,0.84,0.8414709848078965,0.001470984807896536\n0,0.84,nan,nan\n10,0.84,-0.05440211108893698,0.894402111088937\n$"
  COMMAND $<TARGET_FILE:fuzzc> eval tests/golden/approximation.fuzzy --csv ${data}/approximation_rows.csv)
fuzzc_cli_test(import_not_fll EXIT 2 STDERR "import: 'rules/segway.fuzzy' is not an .fll or .fis file" COMMAND $<TARGET_FILE:fuzzc> import rules/segway.fuzzy)
# A name .fuzzy cannot hold is written with '_' for each other character, and the comment says so.
fuzzc_cli_test(import_renames EXIT 0
  STDOUT "# 'in_put' is 'in.put' there\nsystem dotted\n.*input in_put range 0 .. 1 {\n.*if in_put is A then y is c"
  COMMAND $<TARGET_FILE:fuzzc> import ${data}/dotted_name.fll)
fuzzc_cli_test(import_help EXIT 0 STDOUT "usage: fuzzc import FILE.fll\\|FILE.fis \\[-o OUT.fuzzy\\]" COMMAND $<TARGET_FILE:fuzzc> import --help)

# MATLAB's FIS: Octave's toolkit examples (Debian's octave-fuzzy-logic-toolkit) read directly and imported.
set(octave_examples /usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6)
if(EXISTS ${octave_examples}/investment_portfolio.fis)
  foreach(stem investment_portfolio sugeno_tip_calculator)
    fuzzc_cli_test(golden_import_${stem} EXIT 0
      STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/${stem}.fuzzy
      REFRESH "build/dsl/fuzzc/fuzzc import ${octave_examples}/${stem}.fis -o tests/golden/${stem}.fuzzy"
      COMMAND $<TARGET_FILE:fuzzc> import ${octave_examples}/${stem}.fis)
    fuzzc_cli_test(golden_import_${stem}_is_formatted EXIT 0 COMMAND $<TARGET_FILE:fuzzc> fmt --check tests/golden/${stem}.fuzzy)
  endforeach()
  # The three tips at (Food-Quality, Service) = (5, 5); Octave's evalfis prints
  # 10.868108506072003 13.680879449403406 19.138418304699996 (the middle one an
  # ulp away: it merges the equal consequents first, fuzzc sums over rules).
  fuzzc_cli_test(eval_fis EXIT 0
    STDOUT "^Food-Quality,Service,Cheap-Tip,Average-Tip,Generous-Tip\n5,5,10.868108506072003,13.680879449403408,19.138418304699996\n$"
    COMMAND $<TARGET_FILE:fuzzc> eval ${octave_examples}/sugeno_tip_calculator.fis --csv ${data}/tips.csv)
  # A FIS has no maps: table lists its rules, then the grid its rules on two inputs form.
  fuzzc_cli_test(table_fis_grid EXIT 0
    STDOUT "\n\nHeart-Disease-Risk \\(rules of LDL-Level and HDL-Level, from line 76\\)\n  LDL-Level \\\\ HDL-Level  Low-HDL       Moderate-HDL  High-HDL\n  Low                    Medium-Risk   Low-Risk      No-Risk\n"
    COMMAND $<TARGET_FILE:fuzzc> table ${octave_examples}/heart_disease_risk.fis)
  fuzzc_cli_test(import_fis_rule_without_conclusion EXIT 1
    STDERR "rule_without_conclusion.fis:30:1: error: this rule concludes no output, which a .fuzzy rule cannot say\n +30 [|] 2, 0 [(]1[)] : 1"
    COMMAND $<TARGET_FILE:fuzzc> import ${data}/rule_without_conclusion.fis -o -)
  # An input and an output named alike: refused at the second, with a note at the first,
  # by every command that reads the file (import and eval used to take it, eval writing x,x).
  foreach(command "import" "eval --csv ${data}/x_half.csv" "compile -o -")
    string(REPLACE " " ";" command_line "${command}")
    list(GET command_line 0 name)
    fuzzc_cli_test(${name}_shared_variable_name EXIT 1
      STDERR "share_a_name.fis:24:7: error: a variable named 'x' is already declared\n +24 [|] Name='x'\n +[|]       []^]\n.*share_a_name.fis:18:7: note: first declared here\n +18 [|] Name='x'"
      COMMAND $<TARGET_FILE:fuzzc> ${command_line} ${PROJECT_SOURCE_DIR}/tests/dsl/cases/fis_bad/input_and_output_share_a_name.fis)
  endforeach()
  # It still counts in the divisor: at x = 0.5, y = 0.5 · 4 / (0.5 + 0.5).
  fuzzc_cli_test(eval_fis_rule_without_conclusion EXIT 0 STDOUT "^x,y\n0.5,2\n$"
    COMMAND $<TARGET_FILE:fuzzc> eval ${data}/rule_without_conclusion.fis --csv ${data}/x_half.csv)
  # A FIS explained with MATLAB's (Octave's) names, Octave's hedge codes as ^p.
  fuzzc_cli_test(explain_fis EXIT 0
    STDOUT "block 1 \\(conjunction einstein_product, disjunction einstein_sum, implication einstein_product, activation General\\): 4 of 4 rules fired\n.*Age is not Old\\^3 = 0.999829.*Percentage-In-Stocks \\(aggregation einstein_sum, defuzzifier centroid over 101 points\\)"
    COMMAND $<TARGET_FILE:fuzzc> explain ${octave_examples}/investment_portfolio.fis --set Age=40 --set Risk-Tolerance=6)
  fuzzc_cli_test(plot_fis_surface EXIT 0
    STDOUT "Investment-Portfolio: control surface.*>Percentage-In-Stocks over Age and Risk-Tolerance</text>"
    COMMAND $<TARGET_FILE:fuzzc> plot ${octave_examples}/investment_portfolio.fis --what surface --resolution 21)
  fuzzc_cli_test(export_fis_from_fis EXIT 0
    STDOUT "Type='sugeno'.*AggMethod='sum'.*\\[Rules\\]\n1.30 1.30, 1.30 1.20 1 \\(1\\) : 1\n"
    COMMAND $<TARGET_FILE:fuzzc> export ${octave_examples}/sugeno_tip_calculator.fis --to fis -o -)
  fuzzc_cli_test(export_matlab_to_fll_refused EXIT 1
    STDERR "cannot export to fll: .*means what MATLAB's evalfis computes, which an FLL file cannot say; export it to FIS instead"
    COMMAND $<TARGET_FILE:fuzzc> export tests/golden/investment_portfolio.fuzzy --to fll -o -)
endif()
# A fuzzylite system exported back to FLL, key for key.
fuzzc_cli_test(export_system_fll EXIT 0
  STDOUT "OutputVariable: outputFx\n  enabled: true\n  range: -1 1\n  lock-range: false\n  aggregation: none\n  defuzzifier: WeightedAverage TakagiSugeno\n  default: nan\n  lock-previous: true\n  term: f1 Constant 0.84\n"
  COMMAND $<TARGET_FILE:fuzzc> export tests/golden/approximation.fuzzy --to fll -o -)
fuzzc_cli_test(export_system_fis_refused EXIT 1
  STDERR "approximation.fuzzy: error: cannot export to fis: .*approximation.fuzzy means what fuzzylite computes, which a FIS cannot say"
  COMMAND $<TARGET_FILE:fuzzc> export tests/golden/approximation.fuzzy --to fis -o -)
# table on a map with hedged labels, under semantics fuzzylite
fuzzc_cli_test(table_hedged_labels EXIT 0
  STDOUT "^fan \\(line 27\\)\n  temperature \\\\ humidity  \\(somewhat dry\\)  \\(very wet\\)\n  \\(not hot\\)               off             slow\n"
  COMMAND $<TARGET_FILE:fuzzc> table tests/dsl/cases/fuzzylite_good/hedged_grid.fuzzy)
# check and explain on fuzzylite systems
# A FIS's Mamdani output: 101 points miss a term 1 wide, and a term reaching past the range is cut.
fuzzc_cli_test(check_fis_sampling EXIT 0
  STDERR "narrow_output_term.fis:19:1: warning: the number of points 101 samples term 'spike' of output 'y' at 0 points \\(it is 0.99 wide\\); give at least 405\n.*narrow_output_term.fis:19:1: warning: term 'wide' of output 'y' is 1 just beyond the range's end at 100"
  COMMAND $<TARGET_FILE:fuzzc> check ${data}/narrow_output_term.fis)
fuzzc_cli_test(check_fll EXIT 0
  STDERR "Laundry.fll:14:1: warning: term 'more_than_usual' of output 'Detergent' is 1 just beyond the range's end at 80"
  STDOUT "Laundry.fll: 0 errors, 3 warnings; 6 rules in 1 block, 2 inputs, 2 outputs\n$"
  COMMAND $<TARGET_FILE:fuzzc> check ${fuzzylite_examples}/mamdani/Laundry.fll)
# The warnings of every semantics: terms no rule uses, and combinations no rule covers, at the term's place.
fuzzc_cli_test(check_fll_unused_terms EXIT 0
  STDERR "^unused_terms.fll:6:9: warning: term 'spare' of input 'a' is tested by no rule\n    6 \\|   term: spare Triangle 0 0.5 1\n      \\|         \\^\nunused_terms.fll:7:1: warning: input 'b' is tested by no rule\n.*unused_terms.fll:15:9: warning: term 'half' of output 'y' is concluded by no rule\n.*unused_terms.fll:10:1: warning: 1 of 3 combinations of input terms fire no rule for 'y' \\(and it has no default\\)\n.*unused_terms.fll: note: not covered: a is spare\n$"
  STDOUT "^unused_terms.fll: 0 errors, 4 warnings<semicolon> 2 rules in 1 block, 2 inputs, 1 outputs\n$"
  WORKDIR ${PROJECT_SOURCE_DIR}/tests/cli/data
  COMMAND $<TARGET_FILE:fuzzc> check unused_terms.fll)
fuzzc_cli_test(check_fll_did_you_mean EXIT 1
  STDERR "^misspelt_term.fll:21:17: error: unknown term 'hx' \\(did you mean 'hi'\\?\\)\n"
  WORKDIR ${PROJECT_SOURCE_DIR}/tests/cli/data
  COMMAND $<TARGET_FILE:fuzzc> check misspelt_term.fll)
# fuzzylite reads a term it cannot invert at the degree; check says so, and it runs.
fuzzc_cli_test(check_fll_tsukamoto_not_monotonic EXIT 0
  STDERR "tsukamoto_not_monotonic.fll:19:1: warning: term 'peak' of output 'Forced' is not monotonic, so its Tsukamoto defuzzifier cannot invert it: fuzzylite takes the term's membership at the activation degree instead, and so does fuzzc\n"
  STDOUT "tsukamoto_not_monotonic.fll: 0 errors, 5 warnings; 5 rules in 1 block, 2 inputs, 2 outputs\n$"
  COMMAND $<TARGET_FILE:fuzzc> check tests/conformance/engines/tsukamoto_not_monotonic.fll)
fuzzc_cli_test(explain_fll EXIT 0
  STDOUT "Dirt is not high = 0.5\n.*Detergent \\(aggregation Maximum, defuzzifier MeanOfMaximum 500\\)\n  activated, in firing order: less_than_usual 0.5, usual 0.5\n  aggregated set:\n    x   0  8   16        24   32   40   48   56   64   72  80\n    μ   0  0  0.2  0.466667  0.5  0.5  0.5  0.5  0.5  0.4   0\n  Detergent = 47.519999999999996\n"
  COMMAND $<TARGET_FILE:fuzzc> explain ${fuzzylite_examples}/mamdani/Laundry.fll --set Load=1.5 --set Dirt=3)
# fuzzc's rules conclude one output each, and MATLAB divides every output's average by all rules: the FIS export says so.
fuzzc_cli_test(export_fis_several_outputs_warns EXIT 0
  STDERR "^rules/segway.fuzzy: warning: MATLAB divides each output's Sugeno average by the firing strength of every rule, also of the rules that conclude another output"
  COMMAND $<TARGET_FILE:fuzzc> export rules/segway.fuzzy --to fis -o ${CMAKE_CURRENT_BINARY_DIR}/segway_export.fis)
# tune rewrites numbers in .fuzzy text: an FLL or FIS controller is imported first.
fuzzc_cli_test(tune_fll_wants_import EXIT 1
  STDERR "Laundry.fll: error: tune writes a .fuzzy file with new numbers<semicolon> import this one first \\(fuzzc import .*Laundry.fll -o FILE.fuzzy\\)"
  COMMAND $<TARGET_FILE:fuzzc> tune ${fuzzylite_examples}/mamdani/Laundry.fll --vary Load -o ${CMAKE_CURRENT_BINARY_DIR}/not_written.fuzzy)
# Pictures of every system: a fuzzylite Mamdani system's sets, its rule viewer with the implied and aggregated sets.
fuzzc_cli_test(plot_fll_memberships EXIT 0
  STDOUT "Laundry: membership functions.*>less_than_usual</text>.*>more_than_usual</text>"
  COMMAND $<TARGET_FILE:fuzzc> plot ${fuzzylite_examples}/mamdani/Laundry.fll)
fuzzc_cli_test(plot_fll_explain EXIT 0
  STDOUT "Laundry: 3 of 6 rules fired at Load = 1.5, Dirt = 3.*>Dirt is not high: 0.5</text>.*>Detergent = 47.52</text>"
  COMMAND $<TARGET_FILE:fuzzc> plot ${fuzzylite_examples}/mamdani/Laundry.fll --what explain --set Load=1.5 --set Dirt=3)
fuzzc_cli_test(report_fll EXIT 0
  STDOUT "<h1>Laundry</h1>.*small = discrete\\(0, 1, 1, 1, 2, 0.8, 5, 0\\).*6 rules in 1 block<semicolon> fuzzylite's semantics.*warning: term 'more_than_usual'.*Control surfaces"
  COMMAND $<TARGET_FILE:fuzzc> report ${fuzzylite_examples}/mamdani/Laundry.fll -o - --resolution 21)
# A file without maps: its rules, each with where it was written.
fuzzc_cli_test(table_fll_lists_rules EXIT 0
  STDOUT "^block 1: 6 rules\n    1  if Load is small and Dirt is not high then Detergent is less_than_usual  \\([^)]*Laundry.fll:41\\)\n.*    5  if Detergent is usual or Detergent is less_than_usual then Cycle is short  \\([^)]*:45\\)\n"
  COMMAND $<TARGET_FILE:fuzzc> table ${fuzzylite_examples}/mamdani/Laundry.fll)
fuzzc_cli_test(explain_imported_spelling EXIT 0
  STDOUT "block 1 \\(conjunction minimum, disjunction maximum, implication minimum, activation general\\): 2 of 6 rules fired"
  COMMAND $<TARGET_FILE:fuzzc> explain tests/golden/Laundry.fuzzy --set Load=1 --set Dirt=1)
fuzzc_cli_test(tune_needs_the_vehicles_signals EXIT 1
  STDERR "approximation.fuzzy: error: it reads 1 input<semicolon> tune drives the vehicle: its controller reads phi3, phi3_dot, vel_right, vel_left and curv"
  COMMAND $<TARGET_FILE:fuzzc> tune tests/golden/approximation.fuzzy --vary inputX -o ${CMAKE_CURRENT_BINARY_DIR}/not_written.fuzzy)
# A vehicle controller in fuzzylite's semantics (the thesis's, exported and imported back) is tuned as fuzzylite computes it:
# a short local search of the voltages on the scenario.
fuzzc_cli_test(import_segway_fll EXIT 0
  COMMAND $<TARGET_FILE:fuzzc> import tests/golden/segway.fll -o ${CMAKE_CURRENT_BINARY_DIR}/segway_fuzzylite.fuzzy)
fuzzc_cli_test(tune_fuzzylite_semantics EXIT 0
  STDOUT "\\| e_\\* \\| [0-9.]+ \\| -24 → .*\n.*\\| 1 \\| - → - \\| 0.1547 → "
  COMMAND $<TARGET_FILE:fuzzc> tune ${CMAKE_CURRENT_BINARY_DIR}/segway_fuzzylite.fuzzy --vary e_* --objective scenario --global none
          --local-evaluations 6 -o ${CMAKE_CURRENT_BINARY_DIR}/segway_fuzzylite_tuned.fuzzy)
set_tests_properties(cli.import_segway_fll PROPERTIES FIXTURES_SETUP segway_fuzzylite)
set_tests_properties(cli.tune_fuzzylite_semantics PROPERTIES FIXTURES_REQUIRED segway_fuzzylite)
fuzzc_cli_test(plot_imported_takagi_sugeno EXIT 0
  STDOUT "approximation: membership functions.*>NEAR_1</text>.*not drawn, as they vary with the inputs: "
  COMMAND $<TARGET_FILE:fuzzc> plot tests/golden/approximation.fuzzy --what memberships)

fuzzc_cli_test(help EXIT 0 STDOUT "usage: fuzzc COMMAND" COMMAND $<TARGET_FILE:fuzzc> --help)
fuzzc_cli_test(eval_help EXIT 0 STDOUT "usage: fuzzc eval FILE.fuzzy\\|FILE.fll\\|FILE.fis --csv IN.csv" COMMAND $<TARGET_FILE:fuzzc> eval --help)
fuzzc_cli_test(no_command EXIT 2 STDOUT "usage: fuzzc COMMAND" COMMAND $<TARGET_FILE:fuzzc>)
fuzzc_cli_test(unknown_command EXIT 2 STDERR "unknown command 'frobnicate'" COMMAND $<TARGET_FILE:fuzzc> frobnicate)
fuzzc_cli_test(eval_without_csv EXIT 2 STDERR "give the inputs with --csv" COMMAND $<TARGET_FILE:fuzzc> eval ${segway})
fuzzc_cli_test(eval_unknown_option EXIT 2 STDERR "unknown option '--fast'" COMMAND $<TARGET_FILE:fuzzc> eval ${segway} --fast)

# fuzzc compile and fuzzc ir
fuzzc_cli_test(golden_header EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway.hpp
  REFRESH "build/dsl/fuzzc/fuzzc compile rules/segway.fuzzy -o tests/golden/segway.hpp"
  COMMAND $<TARGET_FILE:fuzzc> compile rules/segway.fuzzy -o -)
fuzzc_cli_test(golden_c_header EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway.h
  REFRESH "build/dsl/fuzzc/fuzzc compile rules/segway.fuzzy --lang c -o tests/golden/segway.h"
  COMMAND $<TARGET_FILE:fuzzc> compile rules/segway.fuzzy --lang c -o -)
fuzzc_cli_test(golden_c_q15_header EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway_q15.h
  REFRESH "build/dsl/fuzzc/fuzzc compile rules/segway.fuzzy --lang c --scalar q15 --namespace segway_q15 -o tests/golden/segway_q15.h"
  COMMAND $<TARGET_FILE:fuzzc> compile rules/segway.fuzzy --lang c --scalar q15 --namespace segway_q15 -o -)
fuzzc_cli_test(compile_fixed_needs_c EXIT 2 STDERR "fixed point \\(--scalar q15\\|q31\\) is written as C: add --lang c"
  COMMAND $<TARGET_FILE:fuzzc> compile ${segway} -o x.hpp --scalar q15)
fuzzc_cli_test(compile_bad_lang EXIT 2 STDERR "--lang is c\\+\\+ or c, not 'rust'"
  COMMAND $<TARGET_FILE:fuzzc> compile ${segway} -o x.h --lang rust)
fuzzc_cli_test(compile_c_keyword_prefix EXIT 1 STDERR "prefix 'restrict' cannot be a C name"
  COMMAND $<TARGET_FILE:fuzzc> compile ${segway} -o - --lang c --namespace restrict)
fuzzc_cli_test(golden_ir EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway.ir
  REFRESH "build/dsl/fuzzc/fuzzc ir rules/segway.fuzzy --header > tests/golden/segway.ir"
  COMMAND $<TARGET_FILE:fuzzc> ir rules/segway.fuzzy --header)
# The one IR of a .fuzzy file, and what its pass did: 162 rules of 1 to 5 tests
# lowered to their folds, then factored (tests/golden/segway.ir counts the 174 steps).
fuzzc_cli_test(ir_fuzzc EXIT 0
  STDOUT "system segway [(]rules/segway.fuzzy[)]: [0-9]+ slots.*s7 = membership N s2  # phi3 is N.*s[0-9]+ = finish e_right s[0-9]+  # e_right's value.*output e_left = s[0-9]+: NB[(]s[0-9]+ if s1[)]"
  COMMAND $<TARGET_FILE:fuzzc> ir rules/segway.fuzzy)
fuzzc_cli_test(ir_passes EXIT 0
  STDOUT "# lowered: 459 slots.system segway.*# after factor_lattice [(]exact where an activation is Maximum over rules of Minimum.*[)]: 264 slots.system segway"
  COMMAND $<TARGET_FILE:fuzzc> ir rules/segway.fuzzy --passes)
fuzzc_cli_test(ir_passes_or_header EXIT 2 STDERR "ir: --passes or --header, not both"
  COMMAND $<TARGET_FILE:fuzzc> ir rules/segway.fuzzy --passes --header)
fuzzc_cli_test(compile_help EXIT 0 STDOUT "usage: fuzzc compile FILE.fuzzy -o OUT.hpp" COMMAND $<TARGET_FILE:fuzzc> compile --help)
fuzzc_cli_test(compile_without_output EXIT 2 STDERR "name the header with -o OUT.hpp" COMMAND $<TARGET_FILE:fuzzc> compile ${segway})
fuzzc_cli_test(compile_bad_scalar EXIT 2 STDERR "--scalar is double or float \\(or, with --lang c, q15 or q31\\), not 'half'"
  COMMAND $<TARGET_FILE:fuzzc> compile ${segway} -o x.hpp --scalar half)
fuzzc_cli_test(compile_keyword_namespace EXIT 1 STDERR "namespace 'class' cannot be a C\\+\\+ name"
  COMMAND $<TARGET_FILE:fuzzc> compile ${segway} -o - --namespace class)
fuzzc_cli_test(compile_header_name_input EXIT 1
  STDERR "header_names.fuzzy:3:7: error: input 'scalar' cannot be a C\\+\\+ name \\(the header declares it for its own use\\); rename it in the .fuzzy file\n    3 \\| input scalar [{].*\n +\\| +\\^\n"
  COMMAND $<TARGET_FILE:fuzzc> compile ${data}/header_names.fuzzy -o -)
fuzzc_cli_test(compile_header_name_input_in_c EXIT 0 STDOUT "header_names_scalar scalar;\n  header_names_scalar T;"
  COMMAND $<TARGET_FILE:fuzzc> compile ${data}/header_names.fuzzy --lang c -o -)

# fuzzc compile on fuzzylite's and MATLAB's systems: two goldens (reviewed; the
# [header] conformance tests hold every example's header to the interpreter and
# to fuzzylite bit for bit), and the refusals.
set(fuzzylite_examples /usr/share/doc/fuzzylite/examples)
fuzzc_cli_test(golden_header_mamdani EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/mamdani_tip_calculator.hpp
  REFRESH "build/dsl/fuzzc/fuzzc compile ${fuzzylite_examples}/mamdani/octave/mamdani_tip_calculator.fll -o tests/golden/mamdani_tip_calculator.hpp"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/octave/mamdani_tip_calculator.fll -o -)
fuzzc_cli_test(golden_header_sugeno EXIT 0
  STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/linear_tip_calculator.hpp
  REFRESH "build/dsl/fuzzc/fuzzc compile ${fuzzylite_examples}/takagi-sugeno/octave/linear_tip_calculator.fll -o tests/golden/linear_tip_calculator.hpp"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/takagi-sugeno/octave/linear_tip_calculator.fll -o -)
fuzzc_cli_test(compile_system_c EXIT 0
  STDOUT "typedef double SimpleDimmer_scalar;.*static inline SimpleDimmer_outputs SimpleDimmer_evaluate[(]const SimpleDimmer_inputs[*] in[)]"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/SimpleDimmer.fll -o - --lang c)
fuzzc_cli_test(compile_system_c_state EXIT 0
  STDOUT "#define APPROXIMATION_HAS_STATE 1.*approximation_evaluate[(]const approximation_inputs[*] in, approximation_state[*] state[)]"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/takagi-sugeno/approximation.fll -o - --lang c)
fuzzc_cli_test(compile_system_c_fixed_point EXIT 0
  STDOUT "Fixed point, Q15: SimpleDimmer_scalar is int16_t.*typedef int16_t SimpleDimmer_scalar;.*SimpleDimmer_segment_[(]s[0-9]+, -32767, -16384, 0, 32769, 14[)].*SimpleDimmer_real_outputs SimpleDimmer_outputs_to_real"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/SimpleDimmer.fll -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_q31_fis EXIT 0
  STDOUT "Fixed point, Q31: Mamdani_Tip_Calculator_scalar is int32_t.*Mamdani_Tip_Calculator_fis_centroid_[(]mu, Mamdani_Tip_Calculator_x0, 101, -2147483647, 2147483647[)]"
  COMMAND $<TARGET_FILE:fuzzc> compile ${octave_examples}/mamdani_tip_calculator.fis -o - --lang c --scalar q31)
fuzzc_cli_test(compile_system_c_q15_imported EXIT 0
  STDOUT "from Laundry.fuzzy[.].*System 'Laundry' .fuzzylite 6's semantics.*Fixed point, Q15: Laundry_scalar is int16_t"
  COMMAND $<TARGET_FILE:fuzzc> compile tests/golden/Laundry.fuzzy -o - --lang c --scalar q15)
# The six examples fixed point does not compute, each refused where the reason is.
fuzzc_cli_test(compile_system_c_fixed_refused_curved_input EXIT 1
  STDERR "tsukamoto.fll:6:9: error: fixed point: term 'small' of input 'X' is a Bell, not piecewise linear.*\n +6 [|]   term: small Bell"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/tsukamoto/tsukamoto.fll -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_fixed_refused_all_terms EXIT 1
  STDERR "AllTerms.fll:6:9: error: fixed point: term 'A' of input 'AllInputTerms' is a Sigmoid"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/AllTerms.fll -o - --lang c --scalar q31)
fuzzc_cli_test(compile_system_c_fixed_refused_zmf EXIT 1
  STDERR "investment_portfolio.fis:42:6: error: fixed point: term 'Young' of input 'Age' is a ZShape"
  COMMAND $<TARGET_FILE:fuzzc> compile ${octave_examples}/investment_portfolio.fis -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_fixed_refused_zshape EXIT 1
  STDERR "investment_portfolio.fll:6:9: error: fixed point: term 'Young' of input 'Age' is a ZShape"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/octave/investment_portfolio.fll -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_fixed_refused_function EXIT 1
  STDERR "approximation.fll:40:9: error: fixed point: output 'trueFx' concludes term 'fx', a Function"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/takagi-sugeno/approximation.fll -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_fixed_refused_power EXIT 1
  STDERR "sugeno_tip_calculator.fis:89:2: error: fixed point: a rule raises a degree to the power 0.333.*\n +89 [|]  1.30   1.30,"
  COMMAND $<TARGET_FILE:fuzzc> compile ${octave_examples}/sugeno_tip_calculator.fis -o - --lang c --scalar q15)
fuzzc_cli_test(compile_system_c_integrated_function EXIT 1
  STDERR "integrated_function.fll:8:1: error: output 'power' integrates term 'high', which reads the variables"
  COMMAND $<TARGET_FILE:fuzzc> compile tests/cli/data/integrated_function.fll --lang c -o -)
fuzzc_cli_test(compile_system_float EXIT 0 STDOUT "using scalar = float;.*constexpr scalar x0\\[\\] = [{]  // then 16 zeros\n +0\\.0025f, 0\\.0075f, 0\\.0125f,"
  COMMAND $<TARGET_FILE:fuzzc> compile ${fuzzylite_examples}/mamdani/SimpleDimmer.fll -o - --scalar float)
fuzzc_cli_test(compile_system_highest EXIT 0 STDOUT "rank<O, true, 1>[(][{]s[0-9]+, s[0-9]+[}], place0[)];"
  COMMAND $<TARGET_FILE:fuzzc> compile tests/cli/data/highest.fll -o -)
fuzzc_cli_test(compile_system_integrated_function EXIT 1
  STDERR "integrated_function.fll:8:1: error: output 'power' integrates term 'high', which reads the variables.*\n +8 [|] OutputVariable: power\n +[|] \\^"
  COMMAND $<TARGET_FILE:fuzzc> compile tests/cli/data/integrated_function.fll -o -)
fuzzc_cli_test(ir_header_plan EXIT 0
  STDOUT "C[+][+] header [(]double[)]: what it does with the slots.*two terms in one evaluation's lanes: s3 [(]DARK[)] and s5 [(]MEDIUM[)].*rules in lanes: Power's 3 rules on Ambient"
  COMMAND $<TARGET_FILE:fuzzc> ir ${fuzzylite_examples}/takagi-sugeno/SimpleDimmer.fll --header)
fuzzc_cli_test(ir_system EXIT 0 STDOUT "system SimpleDimmer .*SimpleDimmer.fll.: [0-9]+ slots.*s[0-9]+ = membership DARK s[0-9]+.*output Power = s[0-9]+: HIGH"
  COMMAND $<TARGET_FILE:fuzzc> ir ${fuzzylite_examples}/mamdani/SimpleDimmer.fll)
add_test(NAME cli.compile_system_keeps_output_on_error
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DBROKEN=${PROJECT_SOURCE_DIR}/tests/cli/data/integrated_function.fll
                 -DGOOD=${fuzzylite_examples}/mamdani/SimpleDimmer.fll -DWORK=${CMAKE_CURRENT_BINARY_DIR}/keeps_system_output
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/keeps_output.cmake)

# An internal error (injected) in every command that writes a file: exit 3, one line, nothing written.
add_test(NAME cli.internal_error_writes_nothing
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DSIM=$<TARGET_FILE:segway-sim> -DRULES=${segway}
                 -DFLL=${fuzzylite_examples}/mamdani/SimpleDimmer.fll -DWORK=${CMAKE_CURRENT_BINARY_DIR}/internal_error
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/internal_error.cmake)

# A failed compile leaves an existing output as it was and no temporary file beside it.
add_test(NAME cli.compile_keeps_output_on_error
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DBROKEN=${PROJECT_SOURCE_DIR}/tests/dsl/cases/bad/unknown_term.fuzzy
                 -DGOOD=${segway} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/keeps_output -P ${CMAKE_CURRENT_SOURCE_DIR}/keeps_output.cmake)

# segway-sim, in a folder of its own since it writes plots/ there
set(sim_dir ${CMAKE_CURRENT_BINARY_DIR}/sim)
# The main job: the thesis's table, then the nonlinear plant's with the tuned controller and the 300 s column.
fuzzc_cli_test(sim_main_job EXIT 0 WORKDIR ${sim_dir}
  STDOUT "fuzzy +1.0 +0.0035 .* 7.28 .*lqr +1.0 +0.00035 .*any \\(linear\\).*on the nonlinear plant.*held 300 s.*fuzzy +1.0 +0.0035 .* 4.16 +1.65 .*fuzzy-tuned +1.0 +0.0035 .* 23.2[0-9] +23.2[0-9] .*lqr-corrected +1.0 +0.00035 .*Plots: plots/"
  COMMAND $<TARGET_FILE:segway-sim>)
fuzzc_cli_test(sim_divergence_reported EXIT 0 WORKDIR ${sim_dir}
  STDOUT "diverged at t = 14.52 s"
  COMMAND $<TARGET_FILE:segway-sim> run --controller fuzzy --scenario m1:8 --csv diverged.csv)
fuzzc_cli_test(sim_profile EXIT 0 WORKDIR ${sim_dir}
  STDOUT "lqr-discrete q = 1 bd = 0.00035 scenario .*profile.csv: 4 samples"
  COMMAND $<TARGET_FILE:segway-sim> run --controller lqr-discrete --scenario ${data}/profile.csv)
fuzzc_cli_test(sim_bad_profile EXIT 1 WORKDIR ${sim_dir}
  STDERR "bad_profile.csv:3: error: t = 0.5 but row 1 should be at t = 0.01"
  COMMAND $<TARGET_FILE:segway-sim> run --controller lqr --scenario ${data}/bad_profile.csv)
fuzzc_cli_test(sim_unknown_controller EXIT 2 WORKDIR ${sim_dir}
  STDERR "unknown controller 'pid'; use fuzzy, fuzzy-tuned, lqr, lqr-discrete or lqr-corrected"
  COMMAND $<TARGET_FILE:segway-sim> run --controller pid)
fuzzc_cli_test(sim_model EXIT 0 WORKDIR ${sim_dir}
  STDOUT "open-loop eigenvalues:  4.7221205 .*rank of controllability 6, of observability 6"
  COMMAND $<TARGET_FILE:segway-sim> model)
fuzzc_cli_test(sim_help EXIT 0 WORKDIR ${sim_dir} STDOUT "usage: segway-sim" COMMAND $<TARGET_FILE:segway-sim> --help)

# fuzzc check
fuzzc_cli_test(check_clean EXIT 0 STDOUT "segway.fuzzy: 0 errors, 0 warnings; 162 rules in 1 block, 5 inputs, 2 outputs"
  COMMAND $<TARGET_FILE:fuzzc> check ${segway})
fuzzc_cli_test(check_warnings EXIT 0 STDOUT "out_of_range.fuzzy: 0 errors, 2 warnings; 3 rules"
  STDERR "out_of_range.fuzzy:7:3: warning: term 'far' of input 'x' is 0 all over 0 .. 10"
  COMMAND $<TARGET_FILE:fuzzc> check tests/dsl/cases/good/out_of_range.fuzzy)
fuzzc_cli_test(check_errors EXIT 1 STDOUT "segway.fuzzy: 0 errors.*conflicting_rules.fuzzy: 1 error, 0 warnings\n$"
  STDERR "conflicting_rules.fuzzy:7:27: error: 'y' is given two values"
  COMMAND $<TARGET_FILE:fuzzc> check ${segway} tests/dsl/cases/bad/conflicting_rules.fuzzy)

# fuzzc explain: phi3 = L/2 with the rest at rest is Table 6, row Z: Z and PS at 0.5 each, 6 V.
fuzzc_cli_test(explain EXIT 0
  STDOUT "phi3 = 0.0055 \\[rad\\]:  N 0  Z 0.5  P 0.5.*4 of 162 rules fired \\(conjunction min\\)\n  0.5  .*if phi3 is P and phi3_dot is Z and vel_right is Z and curv is Z then e_right is PS  \\(line 72, Table 6\\)\n            phi3 is P = 0.5, phi3_dot is Z = 1.*e_right \\[V\\]: activations \\(max\\)\n.*  PS     = 12       0.5\n.*e_right = 6 \\(sum"
  COMMAND $<TARGET_FILE:fuzzc> explain ${segway} --set phi3=0.0055 --set phi3_dot=0 --set vel_right=0 --set vel_left=0 --set curv=0)
fuzzc_cli_test(explain_missing_input EXIT 2 STDERR "give every input; missing --set curv=..."
  COMMAND $<TARGET_FILE:fuzzc> explain ${segway} --set phi3=0 --set phi3_dot=0 --set vel_right=0 --set vel_left=0)

# fuzzc table: Table 9 as the thesis prints it
fuzzc_cli_test(table EXIT 0
  STDOUT "Table 9: e_right when curv is N and phi3_dot is Z \\(line 95\\)\n  vel_right \\\\ phi3  N   Z    P\n  N                 NS  PSZ  PS\n  Z                 Z   PS   PM\n  P                 PS  PM   PB\n"
  COMMAND $<TARGET_FILE:fuzzc> table ${segway})
fuzzc_cli_test(table_markdown EXIT 0
  STDOUT "\\*\\*Table 12: e_right when curv is P and phi3_dot is Z \\(line 119\\)\\*\\*\n\n\\| vel_right \\\\ phi3 \\| N \\| Z \\| P \\|\n\\|---\\|:---:\\|:---:\\|:---:\\|\n\\| N \\| NB \\| NM \\| NS \\|\n\\| Z \\| NM \\| NS \\| Z \\|\n\\| P \\| NS \\| NSZ \\| PS \\|"
  COMMAND $<TARGET_FILE:fuzzc> table ${segway} --markdown)

# fuzzc fmt
fuzzc_cli_test(fmt_check_rules EXIT 0 COMMAND $<TARGET_FILE:fuzzc> fmt --check ${segway})
fuzzc_cli_test(fmt_check_unformatted EXIT 1
  STDERR "everything.fuzzy:4:20: error: not in the canonical layout from here on \\('fuzzc fmt -i .*everything.fuzzy' rewrites it\\)\n    4 \\| system everything   # trailing comment\n      \\|                    \\^"
  COMMAND $<TARGET_FILE:fuzzc> fmt --check ${segway} tests/dsl/cases/good/everything.fuzzy)
fuzzc_cli_test(fmt_check_byte_order_mark EXIT 1 STDERR "crlf_bom.fuzzy:1:1: error: starts with a byte-order mark"
  COMMAND $<TARGET_FILE:fuzzc> fmt --check tests/dsl/cases/good/crlf_bom.fuzzy)
fuzzc_cli_test(fmt_prints EXIT 0
  STDOUT "map y {\n  a \\\\ b :  lo    hi\n  lo    :  neg   -\n  hi    :  zero  pos\n}\n"
  COMMAND $<TARGET_FILE:fuzzc> fmt tests/dsl/cases/good/partial.fuzzy)
fuzzc_cli_test(fmt_stdin EXIT 0 STDIN ${segway} STDOUT_FILE ${segway} REFRESH "build/dsl/fuzzc/fuzzc fmt -i rules/segway.fuzzy"
  COMMAND $<TARGET_FILE:fuzzc> fmt -)
fuzzc_cli_test(fmt_stdin_syntax_error EXIT 1 STDIN ${PROJECT_SOURCE_DIR}/tests/dsl/cases/bad/missing_then.fuzzy
  STDERR "^<stdin>:[0-9]+:[0-9]+: error: " COMMAND $<TARGET_FILE:fuzzc> fmt -)
fuzzc_cli_test(fmt_syntax_error EXIT 1 STDERR "missing_then.fuzzy:[0-9]+:[0-9]+: error: "
  COMMAND $<TARGET_FILE:fuzzc> fmt tests/dsl/cases/bad/missing_then.fuzzy)
fuzzc_cli_test(fmt_two_modes EXIT 2 STDERR "give one of them" COMMAND $<TARGET_FILE:fuzzc> fmt --in-place --check ${segway})
fuzzc_cli_test(fmt_two_files_to_stdout EXIT 2 STDERR "unexpected argument" COMMAND $<TARGET_FILE:fuzzc> fmt ${segway} ${segway})
add_test(NAME cli.fmt_in_place
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fmt_in_place
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/fmt_in_place.cmake)

# fuzzc export
foreach(format fll fis)
  fuzzc_cli_test(golden_${format} EXIT 0
    STDOUT_FILE ${PROJECT_SOURCE_DIR}/tests/golden/segway.${format}
    REFRESH "build/dsl/fuzzc/fuzzc export rules/segway.fuzzy --to ${format} -o tests/golden/segway.${format}"
    COMMAND $<TARGET_FILE:fuzzc> export rules/segway.fuzzy --to ${format} -o -)
endforeach()
fuzzc_cli_test(export_unknown_format EXIT 2 STDERR "unknown format 'xml'; fll and fis are supported"
  COMMAND $<TARGET_FILE:fuzzc> export ${segway} --to xml -o -)
fuzzc_cli_test(export_fis_shared_values EXIT 1
  STDERR "shared_values.fuzzy: error: cannot export to fis: output 'y': terms 'a' and 'b' are both 1"
  COMMAND $<TARGET_FILE:fuzzc> export ${data}/shared_values.fuzzy --to fis -o -)

# The error catalogues through compile, both exports and import.
add_test(NAME cli.catalogue_keeps_outputs
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DCASES=${PROJECT_SOURCE_DIR}/tests/dsl/cases/bad
                 -DFLL_CASES=${PROJECT_SOURCE_DIR}/tests/dsl/cases/fll_bad -DFUZZYLITE_CASES=${PROJECT_SOURCE_DIR}/tests/dsl/cases/fuzzylite_bad
                 -DFIS_CASES=${PROJECT_SOURCE_DIR}/tests/dsl/cases/fis_bad -DMATLAB_CASES=${PROJECT_SOURCE_DIR}/tests/dsl/cases/matlab_bad
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/catalogue_outputs -P ${CMAKE_CURRENT_SOURCE_DIR}/catalogue_outputs.cmake)

# segway-sim sweep: the (q, M1) map; of the four runs only q = 1 at 7 N·m holds (its limit is 7.28; q = 0.9 holds less)
fuzzc_cli_test(sim_sweep EXIT 0 WORKDIR ${sim_dir}
  STDOUT "fuzzy bd = 0.0035: 1 of 4 runs \\(q 0.9:1:0.1 x M1 7:7.5:0.5, 24 s each\\) bounded"
  COMMAND $<TARGET_FILE:segway-sim> sweep --controller fuzzy --q 0.9:1:0.1 --m1 7:7.5:0.5 --csv sweep.csv --plot sweep.svg)
fuzzc_cli_test(sim_sweep_bad_grid EXIT 2 WORKDIR ${sim_dir} STDERR "--m1 takes LOW:HIGH:STEP, not '40'"
  COMMAND $<TARGET_FILE:segway-sim> sweep --controller lqr --m1 40)

# The nonlinear plant from the command line
fuzzc_cli_test(sim_model_linear EXIT 0 WORKDIR ${sim_dir}
  STDOUT "nonlinear plant linearised at rest.*open-loop eigenvalues:  3.74"
  COMMAND $<TARGET_FILE:segway-sim> model --model linear)
# at rest with nothing applied nothing moves; the second row is checked against the Jacobian and energy tests' plant
fuzzc_cli_test(sim_rhs EXIT 0 WORKDIR ${sim_dir}
  STDOUT "^phi1,phi1_dot,phi3,phi3_dot,alphaD_dot,alphaE_dot,eD,eE,M1,d_phi1,d_phi1_dot,d_phi3,d_phi3_dot,d_alphaD_dot,d_alphaE_dot\n0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n0.10000000000000001,0.20000000000000001,0.050000000000000003,-0.29999999999999999,2,-1,3,-2,5,0.20000000000000001,"
  COMMAND $<TARGET_FILE:segway-sim> rhs --model nonlinear --csv ${data}/states.csv)
fuzzc_cli_test(sim_rhs_unknown_model EXIT 2 WORKDIR ${sim_dir} STDERR "unknown model 'rigid'; use thesis, linear or nonlinear"
  COMMAND $<TARGET_FILE:segway-sim> rhs --model rigid --csv ${data}/states.csv)
fuzzc_cli_test(sim_run_falls EXIT 0 WORKDIR ${sim_dir} STDOUT "fell at t = [0-9.]+ s \\(past horizontal\\)"
  COMMAND $<TARGET_FILE:segway-sim> run --controller fuzzy --model nonlinear --saturation 24 --scenario m1:20)
fuzzc_cli_test(sim_montecarlo EXIT 0 WORKDIR ${sim_dir}
  STDOUT "20 runs of scenario m1:3 at q = 1, nonlinear plant;.*\nfuzzy +[0-9]+ +[01][.][0-9]+  [0-9.]+ [.][.] [0-9.]+\nlqr +0 +0.000 .*\nlqr-corrected +0 +0.000 "
  COMMAND $<TARGET_FILE:segway-sim> montecarlo --runs 20 --scenario m1:3)

# segway-sim's pictures parse as XML, like fuzzc's (tests/plot)
find_program(XMLLINT xmllint)
if(XMLLINT)
  set_tests_properties(cli.sim_main_job cli.sim_sweep PROPERTIES FIXTURES_SETUP sim_pictures)
  add_test(NAME cli.sim_pictures_valid_svg
           COMMAND ${XMLLINT} --noout ${sim_dir}/plots/fuzzy_q1.0.svg ${sim_dir}/plots/nonlinear_lqr-corrected_q1.2.svg ${sim_dir}/sweep.svg)
  set_tests_properties(cli.sim_pictures_valid_svg PROPERTIES FIXTURES_REQUIRED sim_pictures)
endif()

# fuzzc tune: the command line, a short search, and rules/segway_tuned.fuzzy reproduced.
fuzzc_cli_test(tune_help EXIT 0 STDOUT "usage: fuzzc tune FILE.fuzzy --vary GROUP" COMMAND $<TARGET_FILE:fuzzc> tune --help)
fuzzc_cli_test(tune_without_vary EXIT 2 STDERR "tune: what may move\\? give at least one --vary"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} -o unused.fuzzy)
fuzzc_cli_test(tune_without_output EXIT 2 STDERR "tune: where should the tuned file go\\? give -o OUT.fuzzy"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3)
fuzzc_cli_test(tune_unknown_target EXIT 2 STDERR "tune: --vary phi3,phi4: 'phi4' names no number"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3,phi4 -o unused.fuzzy)
fuzzc_cli_test(tune_target_twice EXIT 2 STDERR "tune: --vary phi3.Z: 'phi3.Z' moves already with --vary phi3"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3 --vary phi3.Z -o unused.fuzzy)
fuzzc_cli_test(tune_bad_bounds EXIT 2 STDERR "tune: --vary phi3=2:1: the factor's bounds are LOW:HIGH with 0 < LOW <= HIGH"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3=2:1 -o unused.fuzzy)
fuzzc_cli_test(tune_past_the_voltage_limit EXIT 2 STDERR "tune: --vary e_right.PB=1.5:2: its singletons pass the 24 V limit for every factor from 1.5"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary e_right.PB=1.5:2 -o unused.fuzzy)
fuzzc_cli_test(tune_not_a_vehicle EXIT 1 STDERR "minimal.fuzzy: error: it reads 1 input; tune drives the vehicle"
  COMMAND $<TARGET_FILE:fuzzc> tune tests/dsl/cases/good/minimal.fuzzy --vary x -o unused.fuzzy)
add_test(NAME cli.tune_short_run
         COMMAND ${CMAKE_COMMAND} -DFUZZC=$<TARGET_FILE:fuzzc> -DSOURCE=${segway} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tune_run
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tune_run.cmake)
# The documented search, start to finish (minutes; not under the sanitizers,
# which change no number and would take an hour).
set(segway_tune_command
  tune rules/segway.fuzzy --vary phi3=1:40 --vary phi3_dot=0.05:8 --vary vel_*=0.5:16 --vary curv=0.25:16
  --vary e_*.?M=0.25:4 --vary e_*.?S=0.05:2 --seed 1)
if(NOT FUZZC_SANITIZE)
  fuzzc_cli_test(tune_reproduces_segway_tuned EXIT 0
    STDOUT_FILE ${PROJECT_SOURCE_DIR}/rules/segway_tuned.fuzzy
    REFRESH "build/dsl/fuzzc/fuzzc tune rules/segway.fuzzy --vary phi3=1:40 --vary phi3_dot=0.05:8 --vary 'vel_*=0.5:16' --vary curv=0.25:16 --vary 'e_*.?M=0.25:4' --vary 'e_*.?S=0.05:2' --seed 1 -o rules/segway_tuned.fuzzy"
    COMMAND $<TARGET_FILE:fuzzc> ${segway_tune_command} -o -)
  set_tests_properties(cli.tune_reproduces_segway_tuned PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
endif()
# The objective's options reach the score: the report states the one searched.
fuzzc_cli_test(tune_objective_options EXIT 0
  STDOUT "Score: the smallest torque held for 20 s with every rung of 1 N·m below it \\(to 0.5 N·m; counted up to 1 N·m\\) less 0.2 per rad·s"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3=1:2 --users 1 --hold-seconds 20 --step 1 --tolerance 0.5 --torque-target 1
          --lean-weight 0.2 --global none --local cobyla --local-evaluations 2 -o ${CMAKE_CURRENT_BINARY_DIR}/objective_options.fuzzy)
fuzzc_cli_test(tune_scenario_objective EXIT 0
  STDOUT "Score: minus 0.1 per rad·s .*\\| 1 \\| - → - \\|"
  COMMAND $<TARGET_FILE:fuzzc> tune ${segway} --vary phi3=1:2 --users 1 --objective scenario
          --global none --local cobyla --local-evaluations 2 -o ${CMAKE_CURRENT_BINARY_DIR}/scenario_objective.fuzzy)
