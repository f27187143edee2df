# rasterpipe_add_golden_test(): placeholder until the golden-comparison issue lands.
function(rasterpipe_add_golden_test)
endfunction()
