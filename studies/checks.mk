# Checks of the campaign variables, made while Make reads the makefiles, i.e. before any
# work; included first by Makefile.studies. A refused value stops Make (exit 2) with a
# message naming the variable, its value and what is allowed. docs/studies.md states the
# rules.
#
# What is assumed: a value set on the command line or in the environment is text from
# someone else. Make would expand a '$' in it wherever the variable is used (and again in
# every $(eval) of the run rules), so such a value is read with $(value ...) only, and a
# '$' in it is refused. Numbers, names and paths must match a pattern that holds no shell
# character, so they need no quoting; free-form values (key=value overrides, command
# prefixes) go to the shell single-quoted, one word each, with $(call sq_words,...).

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

# Kinds of value: re_KIND, the whole-word extended regular expression; what_KIND, the
# message. kPa values get "e3" appended in the scenes, so they take no exponent.
re_count := [1-9][0-9]*
what_count := a positive whole number such as 2
re_kpa := [0-9]+(\.[0-9]+)?
what_kpa := a decimal number of kPa such as 10 or 2.5 (no sign$(comma) no exponent)
re_real := ([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?
what_real := a non-negative number such as 0.3$(comma) 3e-4 or 4
re_name := [A-Za-z0-9_-]+
what_name := a name of letters$(comma) digits$(comma) _ and -
re_path := [A-Za-z0-9_./+,@-]+
what_path := a path of letters$(comma) digits and / . _ - + $(comma) @ (no spaces$(comma) quotes or other shell characters)
re_set := [A-Za-z_][A-Za-z0-9_.]*=.+
what_set := key=value overrides of the scene (a key of letters$(comma) digits$(comma) _ and .$(comma) then =$(comma) then a TOML value)$(comma) separated by spaces$(comma) no spaces inside one
re_state := dry|wet
what_state := dry and/or wet
re_model := table|exact|toroidal
what_model := table$(comma) exact and/or toroidal (the capillary models)
re_slurm_time := (([0-9]+-)?[0-9]+(:[0-9]+){0,2}|UNLIMITED|INFINITE)
what_slurm_time := a Slurm time limit such as 90$(comma) 24:00:00 or 2-12:00:00
re_slurm_mem := [0-9]+[KMGT]?
what_slurm_mem := a Slurm memory size such as 4000 or 4G
re_slurm_name := [A-Za-z0-9_.,-]+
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

# The words of TEXT that do not match REGEX as a whole (the shell sees each word quoted).
bad_words = $(if $(strip $(1)),$(shell printf '%s\n' $(call sq_words,$(1)) | \
  LC_ALL=C grep -Evx -e $(call sq,$(2))))

# $(call check,VARIABLES,KIND[,HOW_MANY]): refuse any of VARIABLES whose words are not of
# KIND or not HOW_MANY.
check = $(foreach v,$(1),$(call check_one,$(v),$(2),$(3)))
check_one = $(call check_dollar,$(1))$(if $(and $(call n_ok_$(3),$(call raw,$(1))),\
  $(if $(call bad_words,$(call raw,$(1)),$(re_$(2))),,ok)),,\
  $(call refuse,$(1),allowed: $(what_$(2))$(what_n_$(3))))
# $(call check_dollar,VARIABLES): refuse a '$' in a value from outside.
check_dollar = $(foreach v,$(1),$(if $(call from_outside,$(v)),$(if $(findstring $$,$(value $(v))),\
  $(call refuse,$(v),Make would expand its '$$'$(comma) so '$$' is not allowed))))

# $(call check_runs): RUNS is one path that is neither the file system's root, nor the
# source tree or a folder above it, nor inside a folder or file of the source tree that
# git tracks (nor in .git); outside a git checkout, a RUNS inside the tree must be under
# runs/.
check_runs = $(call check,RUNS,path,one)$(call check_runs_place,$(shell realpath -m -- \
  $(call sq,$(RUNS))),$(shell realpath -- $(call sq,$(CURDIR))))
check_runs_place = $(if $(or $(filter /,$(1)),$(filter $(1) $(1)/%,$(2))),\
  $(call refuse,RUNS,it is the source tree or a folder that holds it; allowed: a folder \
  outside the source tree$(comma) or inside it but not in a tracked folder (e.g. runs/quick)),\
  $(if $(filter $(2)/%,$(1)),$(call check_runs_top,$(firstword $(subst /, ,$(1:$(2)/%=%))),$(2))))
check_runs_top = $(if $(or $(filter .git,$(1)),$(if $(shell git -C $(call sq,$(2)) rev-parse \
  --is-inside-work-tree 2>/dev/null),$(shell git -C $(call sq,$(2)) ls-files -- $(call sq,$(1)) \
  | head -n 1),$(filter-out runs,$(1)))),$(call refuse,RUNS,it lies in $(1) of the source tree (a \
  folder or file that git tracks$(comma) or outside a git checkout not runs/); allowed: a folder outside the source tree$(comma) or inside it but not \
  in a tracked folder (e.g. runs/quick)))
