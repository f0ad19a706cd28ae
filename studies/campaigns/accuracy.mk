# accuracy: what each numerical choice costs in time and in accuracy (docs/accuracy.md).
# The paper's wet triaxial (σ3 = 10 kPa, Δu = 30 kPa, wetting) and its dry twin, on the
# scale's sample, from a converged reference; one knob varied at a time.
#   make -f Makefile.studies accuracy [SCALE=quick] [axis variables below]
# Not part of `quick`/`paper`: it is a study of the method, not of the material.
#
# Every run differs from its state's reference in the knob's keys only; `pendular-post
# accuracy` finds the knob by comparing each run's effective scene with the reference,
# so a run can not be filed under the wrong knob.
ACCURACY_STATES      ?= dry wet
ACCURACY_CONFINEMENT ?= 10
ACCURACY_SUCTION     ?= 30
ACCURACY_MAX_STRAIN  ?= 0.06
# The reference: a time step of 0.2 dt_crit, inertial number 3e-4, the scene's damping
# and skin, tables at 4 times the default node density.
ACCURACY_REF_SAFETY   ?= 0.2
ACCURACY_REF_INERTIAL ?= 3e-4
ACCURACY_REF_TABLES   ?= 4
# Axes (the reference value is left out: the reference is its point on every axis).
ACCURACY_SAFETY    ?= 0.05 0.1 0.3 0.5 0.8
ACCURACY_INERTIAL  ?= 1e-4 1e-3 3e-3 1e-2 3e-2 1e-1
ACCURACY_DAMPING   ?= 0.05 0.1 0.4 0.7
ACCURACY_SKIN      ?= 0.1 1
ACCURACY_TABLES    ?= 0.25 0.5 1 2 8
ACCURACY_MODELS    ?= toroidal
# The exact model solves every meniscus at every step (3.3 s per step at 1,000 spheres): a
# run with it stops at this axial strain, enough for the start of compression (Sr, K_m).
# Off by default (about an hour at 1,000 spheres); docs/accuracy.md compares it with the
# tables on the wet state directly. E.g. ACCURACY_EXACT_STRAIN=0.0002.
ACCURACY_EXACT_STRAIN ?=
# Round-off floor: the reference with its time step changed by k·1e-6 (no physical
# change). The spread of these runs is the chaotic scatter a knob's error is read against.
ACCURACY_FLOOR     ?= 1 2 3
# Sample size N and seeds: each (N, seed) compacts its own sample; the scale's sample
# (its N, seed 1) is the reference's.
ACCURACY_SIZES     ?= 500 1000 2000 5000 10000
ACCURACY_SEEDS_500   ?= 1 2 3 4
ACCURACY_SEEDS_1000  ?= 1 2 3 4
ACCURACY_SEEDS_2000  ?= 1 2 3
ACCURACY_SEEDS_5000  ?= 1 2
ACCURACY_SEEDS_10000 ?= 1
# Confinements added to the reference and to the scale's own settings for Φ and c.
ACCURACY_CONFINEMENTS ?= 5 20
ACCURACY_ROW_STEPS ?= 200
$(call check,ACCURACY_STATES,state,some)
$(call check,ACCURACY_CONFINEMENT ACCURACY_SUCTION,kpa,one)
$(call check,ACCURACY_CONFINEMENTS,kpa)
$(call check,ACCURACY_MAX_STRAIN ACCURACY_REF_SAFETY ACCURACY_REF_INERTIAL ACCURACY_REF_TABLES,real,one)
$(call check,ACCURACY_SAFETY ACCURACY_INERTIAL ACCURACY_DAMPING ACCURACY_SKIN ACCURACY_TABLES,real)
$(call check,ACCURACY_EXACT_STRAIN,real,opt)
$(call check,ACCURACY_MODELS,model)
$(call check,ACCURACY_FLOOR ACCURACY_SIZES,count)
$(call check,ACCURACY_ROW_STEPS,count,one)
$(call check,$(addprefix ACCURACY_SEEDS_,$(ACCURACY_SIZES)),count)

ACCURACY := $(RUNS)/accuracy
OUTPUT_DIRS += $(ACCURACY)

# Inertial number I = ε̇·d·√(ρ/p) (GDR MiDi 2004), d the mean diameter Rmin + Rmax of the
# uniform radius distribution, p = σ3: the strain rate of I, from the base scene's keys.
acc_scene_key = $(shell awk -v want='$(1)' '/^[ \t]*\[/ { s = $$0; gsub(/[][ \t]/, "", s); next } \
  { l = $$0; sub(/#.*/, "", l); n = index(l, "="); if (!n) next; k = substr(l, 1, n - 1); \
  v = substr(l, n + 1); gsub(/[ \t]/, "", k); gsub(/[ \t]/, "", v); \
  if ((s == "" ? k : s "." k) == want) { print v; exit } }' $(BASE_SCENE))
# The base scene's values that enter the awk programs here: numbers only (the file is
# read as text, before the solver has checked it).
acc_keys := particles.count particles.radius_min particles.radius_max particles.density \
  loading.strain_rate engine.timestep_safety
$(foreach k,$(acc_keys),$(eval base_scene.$(k) := $$(call acc_scene_key,$(k))))
$(call check,$(addprefix base_scene.,$(acc_keys)),real,opt)
acc_scale_count := $(base_scene.particles.count)
acc_rate_per_I := $(shell awk 'BEGIN { printf "%.10g", 1 / (($(base_scene.particles.radius_min) + \
  $(base_scene.particles.radius_max)) * sqrt($(base_scene.particles.density) / \
  ($(ACCURACY_CONFINEMENT) * 1e3))) }')
acc_rate = $(shell awk 'BEGIN { printf "%.6g", $(1) * $(acc_rate_per_I) }')

# Series rows at the same axial-strain spacing in every run (the reference's: a row every
# ACCURACY_ROW_STEPS steps), so that the peak's moving average spans the same strain
# whatever the time step or the rate: $(call acc_rows,FACTOR), FACTOR = the knob's
# dt·ε̇ relative to the reference's.
acc_rows = --set output.series_interval=$(shell awk 'BEGIN { n = int($(ACCURACY_ROW_STEPS) / \
  ($(1)) + 0.5); print n < 1 ? 1 : n }')

# The scale's own settings (timestep_safety: the solver's default 0.3 when the base scene
# leaves it out) on the reference's strain spacing of rows.
acc_scale_rows = $(call acc_rows,$(or $(base_scene.engine.timestep_safety),0.3) * \
  $(base_scene.loading.strain_rate) / ($(ACCURACY_REF_SAFETY) * \
  $(call acc_rate,$(ACCURACY_REF_INERTIAL))))

# The reference of one state (dry or wet), as overrides of the base scene. Equilibrium
# stages get a step budget so that a knob that can not reach equilibrium fails in minutes.
acc_common = --set loading.max_axial_strain=$(ACCURACY_MAX_STRAIN) \
  --set equilibrium.max_steps=400000 --set output.vtk=false \
  --set output.series_interval=$(ACCURACY_ROW_STEPS)
acc_ref_knobs = --set engine.timestep_safety=$(ACCURACY_REF_SAFETY) \
  --set loading.strain_rate=$(call acc_rate,$(ACCURACY_REF_INERTIAL))
acc_dry = $(call dry_overrides,$(1)) $(acc_common)
acc_wet = $(call wet_overrides,$(ACCURACY_SUCTION),wetting,$(1)) $(acc_common) \
  --set capillary.table_refinement=$(ACCURACY_REF_TABLES)
acc_state = $(if $(filter wet,$(1)),$(call acc_wet,$(2)),$(call acc_dry,$(2)))

# $(call acc_run,STATE,ID,OVERRIDES[,FROM]): one run of the study; FROM defaults to the
# scale's sample.
acc_run = $(eval $(call run_rules,$(ACCURACY)/$(1)/$(2),\
  $(call acc_state,$(1),$(ACCURACY_CONFINEMENT)) $(3),$(if $(4),$(4),$(SAMPLE)),accuracy))

# Samples of the size axis: generation and compaction as the scale's sample.
acc_sample = $(ACCURACY)/samples/N$(1)-seed$(2)
$(foreach n,$(ACCURACY_SIZES),$(foreach s,$(ACCURACY_SEEDS_$(n)),\
  $(if $(and $(filter $(n),$(acc_scale_count)),$(filter 1,$(s))),,\
  $(eval $(call run_rules,$(call acc_sample,$(n),$(s)),$(sample_overrides) \
  --set particles.count=$(n) --set particles.seed=$(s),,accuracy)))))

define acc_state_runs
$(call acc_run,$(1),reference,$(acc_ref_knobs))
$(foreach v,$(ACCURACY_SAFETY),$(call acc_run,$(1),safety-$(v),$(acc_ref_knobs) \
  --set engine.timestep_safety=$(v) $(call acc_rows,$(v) / $(ACCURACY_REF_SAFETY))))
$(foreach v,$(ACCURACY_INERTIAL),$(call acc_run,$(1),inertial-$(v),$(acc_ref_knobs) \
  --set loading.strain_rate=$(call acc_rate,$(v)) $(call acc_rows,$(v) / $(ACCURACY_REF_INERTIAL))))
$(foreach v,$(ACCURACY_DAMPING),$(call acc_run,$(1),damping-$(v),$(acc_ref_knobs) \
  --set engine.damping=$(v)))
$(foreach v,$(ACCURACY_SKIN),$(call acc_run,$(1),skin-$(v),$(acc_ref_knobs) \
  --set engine.skin_ratio=$(v)))
$(foreach k,$(ACCURACY_FLOOR),$(call acc_run,$(1),floor-$(k),$(acc_ref_knobs) \
  --set engine.timestep_safety=$(shell awk 'BEGIN { printf "%.10g", \
  $(ACCURACY_REF_SAFETY) * (1 + $(k) * 1e-6) }')))
$(foreach n,$(ACCURACY_SIZES),$(foreach s,$(ACCURACY_SEEDS_$(n)),\
  $(if $(and $(filter $(n),$(acc_scale_count)),$(filter 1,$(s))),,\
  $(call acc_run,$(1),N$(n)-seed$(s),$(acc_ref_knobs) --set particles.count=$(n) \
  --set particles.seed=$(s),$(call acc_sample,$(n),$(s))))))
$(foreach c,$(ACCURACY_CONFINEMENTS),$(eval $(call run_rules,\
  $(ACCURACY)/$(1)/reference_sigma3-$(c)kPa,$(call acc_state,$(1),$(c)) $(acc_ref_knobs),\
  $(SAMPLE),accuracy)))
$(foreach c,$(ACCURACY_CONFINEMENT) $(ACCURACY_CONFINEMENTS),$(eval $(call run_rules,\
  $(ACCURACY)/$(1)/scale-settings_sigma3-$(c)kPa,\
  $(if $(filter wet,$(1)),$(call wet_overrides,$(ACCURACY_SUCTION),wetting,$(c)),\
  $(call dry_overrides,$(c))) $(acc_common) $(acc_scale_rows),$(SAMPLE),accuracy)))
endef
$(foreach s,$(ACCURACY_STATES),$(eval $(call acc_state_runs,$(s))))
ifneq ($(filter wet,$(ACCURACY_STATES)),)
$(foreach v,$(ACCURACY_TABLES),$(call acc_run,wet,tables-$(v),$(acc_ref_knobs) \
  --set capillary.table_refinement=$(v)))
$(foreach m,$(ACCURACY_MODELS),$(call acc_run,wet,model-$(m),$(acc_ref_knobs) \
  --set 'capillary.model="$(m)"'))
$(if $(ACCURACY_EXACT_STRAIN),$(call acc_run,wet,model-exact,$(acc_ref_knobs) \
  --set 'capillary.model="exact"' --set loading.max_axial_strain=$(ACCURACY_EXACT_STRAIN)))
endif
$(eval $(call campaign_scenes,accuracy))

ACCURACY_RUNS := $(filter-out $(ACCURACY)/samples/%,$(RUNS_accuracy))
ACCURACY_TABLE_DIR := $(ACCURACY)/tables

.PHONY: accuracy
accuracy: $(ACCURACY_TABLE_DIR)/accuracy.json
	@cat $(ACCURACY_TABLE_DIR)/accuracy.md

$(ACCURACY_TABLE_DIR)/accuracy.json: $(addsuffix /run.h5,$(ACCURACY_RUNS)) | $(POST)
	$(POST) accuracy $(foreach s,$(ACCURACY_STATES),--reference $(ACCURACY)/$(s)/reference/run.h5) \
	  $^ --out $(@D) -q

# Figures: for each knob, the relative error of every quantity against the wall time per
# run, log-log, with the floor of q_peak and ε1 at peak as flat lines (the reference, at
# error 0, is off a log axis; the skin changes nothing and has its table only).
acc_axis_timestep_safety := $(ACCURACY_SAFETY)
acc_axis_inertial_number := $(ACCURACY_INERTIAL)
acc_axis_damping := $(ACCURACY_DAMPING)
acc_axis_sample_size := $(ACCURACY_SIZES)
acc_axis_capillary_model := $(ACCURACY_TABLES) $(ACCURACY_MODELS)
acc_errors_dry := q_peak_rel_err,eps1_peak_rel_err
acc_errors_wet := $(acc_errors_dry),Sr_start_rel_err,Sr_peak_rel_err,Km_start_rel_err,Km_peak_rel_err
define acc_figure
$(FIGURES)/accuracy-$(1)-$(2).png: $(ACCURACY_TABLE_DIR)/accuracy.json | $$(RENDER)
	@mkdir -p $$(@D)
	$$(RENDER) table $$(<D)/knob_$(1)_$(2).csv --x wall_s \
	  --y $(acc_errors_$(1)),q_peak_floor,eps1_peak_floor --xlog --ylog \
	  --y-label 'relative error against the reference' --title '$(1): $(subst _, ,$(2))' -o $$@
ACCURACY_FIGURES += $(FIGURES)/accuracy-$(1)-$(2).png
endef
$(foreach k,timestep_safety inertial_number damping sample_size,$(if $(acc_axis_$(k)),\
  $(foreach s,$(ACCURACY_STATES),$(eval $(call acc_figure,$(s),$(k))))))
$(if $(and $(acc_axis_capillary_model),$(filter wet,$(ACCURACY_STATES))),\
  $(eval $(call acc_figure,wet,capillary_model)))

.PHONY: accuracy-figures
accuracy-figures: $(ACCURACY_FIGURES)
accuracy: accuracy-figures
