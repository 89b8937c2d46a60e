" Vim syntax for fuzzc's .fuzzy rule files (docs/language.md).
" Install: copy to ~/.vim/syntax/fuzzy.vim and add
"   autocmd BufRead,BufNewFile *.fuzzy setfiletype fuzzy
if exists("b:current_syntax")
  finish
endif

syn keyword fuzzyDeclaration system input output map
syn keyword fuzzyKeyword     when if then and is range default
syn keyword fuzzyOperator    conjunction aggregation defuzzifier
syn keyword fuzzyBuiltin     triangle trapezoid shoulder_left shoulder_right
syn keyword fuzzyBuiltin     min prod max sum weighted_average weighted_sum
syn match   fuzzyNumber      "\v[-+]?(\d+(\.\d+)?|\.\d+)([eE][-+]?\d+)?"
syn match   fuzzyUnit        "\[[^\]\n]*\]"
syn match   fuzzyGridMark    "[\\:\-]"
syn match   fuzzyComment     "#.*$"

hi def link fuzzyDeclaration Statement
hi def link fuzzyKeyword     Keyword
hi def link fuzzyOperator    Type
hi def link fuzzyBuiltin     Function
hi def link fuzzyNumber      Number
hi def link fuzzyUnit        String
hi def link fuzzyGridMark    Delimiter
hi def link fuzzyComment     Comment

let b:current_syntax = "fuzzy"
