# Checks of the campaign variables, made while Make reads the makefiles, i.e. before any
# work; included first by Makefile.studies. A refused value stops Make (exit 2) with a
# message naming the variable, its value and what is allowed. docs/studies.md states the
# rules.
#
# What is assumed: a value set on the command line or in the environment is text from
# someone else. Make would expand a '$' in it wherever the variable is used (and again in
# every $(eval) of the run rules), so such a value is read with $(value ...) only, and a
# '$' in it is refused. Numbers, names and paths may hold no shell character, so they
# need no quoting; free-form values (key=value overrides, command prefixes) go to the
# shell single-quoted, one word each, with $(call sq_words,...).

empty :=
space := $(empty) $(empty)
comma := ,

# $(call sq,TEXT): TEXT as one single-quoted shell word ('\'' for a ' inside).
sq = '$(subst ','\'',$(1))'
# $(call sq_words,TEXT): each word of TEXT single-quoted.
sq_words = $(foreach w,$(1),$(call sq,$(w)))

# Set from outside the makefiles (command line, environment): read it unexpanded.
from_outside = $(filter command% environment%,$(origin $(1)))
raw = $(if $(call from_outside,$(1)),$(value $(1)),$($(1)))
refuse = $(error $(1)='$(call raw,$(1))' is refused: $(2))

# Characters, and $(call drop,TEXT,CHARACTERS): TEXT without any of them. The checks are
# Make's own text functions: no value is handed to a shell to be checked. (Make strips
# the blanks around an $(if)/$(and) argument before expanding it, not those of what it
# expands to: hence the $(strip ...) of results.)
digits := 0 1 2 3 4 5 6 7 8 9
letters := a b c d e f g h i j k l m n o p q r s t u v w x y z \
  A B C D E F G H I J K L M N O P Q R S T U V W X Y Z
drop = $(if $(2),$(call drop,$(subst $(firstword $(2)),,$(1)),$(wordlist 2,$(words $(2)),$(2))),$(1))
only = $(if $(1),$(if $(strip $(call drop,$(1),$(2))),,ok))

# Kinds of value: ok_KIND, non-empty when one word is of the kind; what_KIND, what the
# refusal says is allowed. kPa values get "e3" appended in the scenes, so they take no
# exponent.
ok_count = $(and $(call only,$(1),$(digits)),$(if $(filter 0%,$(1)),,ok))
what_count := a positive whole number such as 2
ok_decimal = $(and $(call only,$(subst .,,$(1)),$(digits)),\
  $(filter 1 2,$(words $(subst ., ,$(1)))),$(if $(findstring ..,$(1)),,ok))
ok_kpa = $(and $(call ok_decimal,$(1)),$(if $(filter .% %.,$(1)),,ok))
what_kpa := a decimal number of kPa such as 10 or 2.5 (no sign$(comma) no exponent)
ok_real = $(call ok_real_parts,$(subst e, ,$(subst E,e,$(1))),$(1))
ok_real_parts = $(and $(call ok_decimal,$(firstword $(1))),$(if $(filter e% %e,$(2)),,ok),\
  $(if $(findstring ee,$(2)),,ok),$(filter 1 2,$(words $(1))),\
  $(if $(word 2,$(1)),$(call ok_exponent,$(word 2,$(1))),ok))
ok_exponent = $(call only,$(patsubst +%,%,$(patsubst -%,%,$(1))),$(digits))
what_real := a non-negative number such as 0.3$(comma) 3e-4 or 4
ok_name = $(call only,$(1),$(letters) $(digits) _ -)
what_name := a name of letters$(comma) digits$(comma) _ and -
ok_path = $(call only,$(1),$(letters) $(digits) _ . / + $(comma) @ -)
what_path := a path of letters$(comma) digits and / . _ - + $(comma) @ (no spaces$(comma) \
  quotes or other shell characters)
ok_set = $(and $(filter-out =% %=,$(1)),$(findstring =,$(1)),\
  $(call only,$(firstword $(subst =, ,$(1))),$(letters) $(digits) _ .))
what_set := key=value overrides of the scene (a key of letters$(comma) digits$(comma) _ and \
  .$(comma) then =$(comma) then a TOML value)$(comma) separated by spaces$(comma) no spaces \
  inside one
ok_flag = $(filter 0 1,$(1))
what_flag := 0 or 1
ok_state = $(filter dry wet,$(1))
what_state := dry and/or wet
ok_model = $(filter table exact toroidal,$(1))
what_model := table$(comma) exact and/or toroidal (the capillary models)
ok_slurm_time = $(or $(filter UNLIMITED INFINITE,$(1)),$(call only,$(1),$(digits) : -))
what_slurm_time := a Slurm time limit such as 90$(comma) 24:00:00 or 2-12:00:00
ok_slurm_mem = $(call only,$(patsubst %K,%,$(patsubst %M,%,$(patsubst %G,%,$(patsubst %T,%,\
  $(1))))),$(digits))
what_slurm_mem := a Slurm memory size such as 4000 or 4G
ok_slurm_name = $(call only,$(1),$(letters) $(digits) _ . $(comma) -)
what_slurm_name := a Slurm partition or account name of letters$(comma) digits and _ . - $(comma)

# How many words: one, opt (none or one), some (at least one), empty: any number.
n_ok_one = $(filter 1,$(words $(1)))
n_ok_opt = $(filter 0 1,$(words $(1)))
n_ok_some = $(strip $(1))
n_ok_ = ok
what_n_one := $(space)(one value)
what_n_opt := $(space)(one value or none)
what_n_some := $(space)(one value or more$(comma) separated by spaces)
what_n_ := $(space)(values separated by spaces$(comma) or none)

# $(call check,VARIABLES,KIND[,HOW_MANY]): refuse any of VARIABLES whose words are not of
# KIND or not HOW_MANY.
check = $(foreach v,$(1),$(call check_one,$(v),$(2),$(3)))
check_one = $(call check_dollar,$(1))$(if $(and $(call n_ok_$(3),$(call raw,$(1))),\
  $(call all_ok,$(2),$(call raw,$(1)))),,$(call refuse,$(1),allowed: $(what_$(2))$(what_n_$(3))))
all_ok = $(if $(strip $(foreach w,$(2),$(if $(strip $(call ok_$(1),$(w))),,bad))),,ok)
# $(call check_dollar,VARIABLES): refuse a '$' in a value from outside.
check_dollar = $(foreach v,$(1),$(if $(call from_outside,$(v)),$(if $(findstring $$,$(value $(v))),\
  $(call refuse,$(v),Make would expand its '$$'$(comma) so '$$' is not allowed))))

# $(call check_runs): RUNS is one path that is neither the file system's root, nor the
# source tree or a folder above it, nor inside a folder or file of the source tree that
# git tracks (nor in .git); outside a git checkout, a RUNS inside the tree must be under
# runs/. Symbolic links are resolved (realpath) before the comparison.
runs_allowed := allowed: a folder outside the source tree$(comma) or inside it but not in \
  a tracked folder (e.g. runs/quick)
check_runs = $(call check,RUNS,path,one)$(call check_runs_place,$(shell realpath -m -- \
  $(call sq,$(RUNS))),$(shell realpath -- $(call sq,$(CURDIR))))
check_runs_place = $(if $(or $(filter /,$(1)),$(filter $(1) $(1)/%,$(2))),\
  $(call refuse,RUNS,it is the source tree or a folder that holds it; $(runs_allowed)),\
  $(if $(filter $(2)/%,$(1)),$(call check_runs_top,$(firstword $(subst /, ,$(1:$(2)/%=%))),$(2))))
# $(call check_runs_top,TOP,SOURCE_TREE): TOP, RUNS's first folder in the tree.
check_runs_top = $(if $(or $(filter .git,$(1)),$(if $(call in_git,$(2)),$(call tracked,$(2),$(1)),\
  $(filter-out runs,$(1)))),$(call refuse,RUNS,it lies in $(1) of the source tree (tracked by \
  git$(comma) or outside a git checkout not runs/); $(runs_allowed)))
in_git = $(shell git -C $(call sq,$(1)) rev-parse --is-inside-work-tree 2>/dev/null)
tracked = $(shell git -C $(call sq,$(1)) ls-files -- $(call sq,$(2)) | head -n 1)
