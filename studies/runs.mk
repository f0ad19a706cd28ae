# How one run becomes Make targets; included by Makefile.studies before the campaigns.
#
# A run is a folder $(RUNS)/<campaign>/<id>/ holding
#   scene.toml   the exact scene it runs: the scale's base scene with the run's overrides,
#                every key explicit (`pendular-solve scene`); rewritten only when a key
#                changes (comments aside), so changing a run's parameters redoes that run
#                and nothing else
#   run.h5       the results; the run is done when it exists (the solver writes run.h5.part
#                and renames it at the end)
#   vtk/, run.pvd, run.log
# The solver is an order-only prerequisite: rebuilding pendular keeps finished runs.

# What sends a run to its machine. RUNNER=slurm: one `srun` job per run, with the
# resources below; any other value is used as a command prefix as it is.
SLURM_TIME      ?= 24:00:00
SLURM_MEM       ?=
SLURM_PARTITION ?=
SLURM_ACCOUNT   ?=
SLURM_FLAGS     ?=
$(call check,SLURM_TIME,slurm_time,one)
$(call check,SLURM_MEM,slurm_mem,opt)
$(call check,SLURM_PARTITION SLURM_ACCOUNT,slurm_name,opt)
$(call check_dollar,RUNNER SLURM_FLAGS)
# RUNNER and SLURM_FLAGS are words of a command: each reaches the shell quoted, as one
# argument, so a ; | ` or quote in them is an argument, never shell syntax.
ifeq ($(RUNNER),slurm)
run_prefix = srun --job-name=pendular-$(subst /,.,$(patsubst $(RUNS)/%,%,$(1))) --ntasks=1 \
  --cpus-per-task=$(THREADS) --time=$(SLURM_TIME) $(if $(SLURM_MEM),--mem=$(SLURM_MEM)) \
  $(if $(SLURM_PARTITION),--partition=$(SLURM_PARTITION)) \
  $(if $(SLURM_ACCOUNT),--account=$(SLURM_ACCOUNT)) $(call sq_words,$(SLURM_FLAGS))
else
run_prefix = $(call sq_words,$(RUNNER))
endif

# The folders the layer makes in RUNS: SAMPLE, the compacted sample (below); FIGURES,
# every campaign's pictures, named <campaign>-<figure>.png; each campaign adds its own.
SAMPLE := $(RUNS)/sample
FIGURES := $(RUNS)/figures
OUTPUT_DIRS := $(SAMPLE) $(FIGURES)
# A RUNS made by this layer holds RUNS_MARKER; `clean` removes only such a folder's
# OUTPUT_DIRS. The layer marks a folder that is new or empty, or that holds nothing but
# folders of those names (runs made before the marker existed) or a marker that a
# concurrent make has just written; it refuses to run in any other folder.
RUNS_MARKER := $(RUNS)/.pendular-runs
$(RUNS_MARKER):
	@mkdir -p $(RUNS)
	@other=$$(ls -A $(RUNS) | LC_ALL=C grep -vxF $(foreach d,$(@F) $(notdir $(OUTPUT_DIRS)),-e $(d)) \
	  | head -n 5 | paste -s -d ' '); if [ -n "$$other" ]; then \
	  echo "RUNS='$(RUNS)' is refused: it holds $$other, which Makefile.studies did not make;" \
	    "allowed: a new or empty folder, or one made by Makefile.studies (holding $(@F))" >&2; \
	  exit 2; fi
	@echo 'Runs made by Makefile.studies; its `clean` removes their campaign folders only.' > $@

.PHONY: FORCE
FORCE:

# $(call run_rules,DIR,OVERRIDES,FROM_RUN,CAMPAIGN)
#   DIR        the run's folder
#   OVERRIDES  --set options applied to the base scene
#   FROM_RUN   folder of the run whose state.h5 this run starts from (empty: none)
#   CAMPAIGN   the campaign's name: a run starts only once every scene of its campaign
#              has been written, i.e. validated, so a bad override stops the campaign
#              before any work
define run_rules
$(1)/scene.toml: $$(BASE_SCENE) FORCE | $$(SOLVER) $$(RUNS_MARKER)
	@mkdir -p $$(@D)
	@$$(SOLVER) scene $$(BASE_SCENE) $(2) > $$@.new || { rm -f $$@.new; exit 2; }
	@if cmp -s <(grep -v '^#' $$@.new) <(grep -v '^#' $$@ 2>/dev/null); then rm -f $$@.new; \
	  else mv $$@.new $$@; fi

$(1)/run.h5: $(1)/scene.toml $(if $(3),$(3)/run.h5) | $$(SOLVER) $(4)-scenes
	$$(call run_prefix,$(1)) $$(SOLVER) run $$< --out $$(@D) --threads $$(THREADS) --quiet \
	  $(if $(3),--from $(3)/state.h5)
# The solver writes run.h5 only whole (renamed from run.h5.part), so a failed recipe never
# leaves a partial one; and a run refused because another make's run holds the folder must
# not delete the run.h5 that one has just finished (.DELETE_ON_ERROR would).
.PRECIOUS: $(1)/run.h5

SCENES_$(4) += $(1)/scene.toml
RUNS_$(4) += $(1)
endef

# $(call campaign_scenes,CAMPAIGN): CAMPAIGN-scenes writes (validates) all its scenes;
# CAMPAIGN-runs makes its runs only (no tables, no figures).
define campaign_scenes
.PHONY: $(1)-scenes $(1)-runs
$(1)-scenes: $$(SCENES_$(1))
$(1)-runs: $$(addsuffix /run.h5,$$(RUNS_$(1)))
endef

# $(call wet_overrides,SUCTION_kPa,BRANCH,CONFINEMENT_kPa): a wet triaxial from the sample:
# friction switched to the test value, suction switched on for the branch and
# re-equilibrated under the confinement, then compression at constant suction.
wet_overrides = --set 'stages=["friction", "wet", "triaxial"]' --set loading.confinement=$(3)e3 \
  --set capillary.suction=$(1)e3 --set 'capillary.branch="$(2)"'
dry_overrides = --set 'stages=["friction", "triaxial"]' --set loading.confinement=$(1)e3

# The compacted sample of this scale, shared by every campaign: generation and isotropic
# compaction at 1° friction, saved as state.h5 for the runs to start from.
sample_overrides := --set 'stages=["generate", "compact", "save_state"]'
$(eval $(call run_rules,$(SAMPLE),$(sample_overrides),,sample))
$(eval $(call campaign_scenes,sample))
