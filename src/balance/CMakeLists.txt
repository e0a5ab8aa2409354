# Algorithm 2: the 1-irregular forest (docs/balance.md; Section 4.4.1).
metree_stage_library(balance SOURCES balance.cpp leaf_check.cpp work_list.cpp USES forest)
