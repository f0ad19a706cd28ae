# triaxial: drained triaxial compressions, confinement × hydraulic state, all from the
# scale's compacted sample (paper: "Macroscopical behaviour", Figs. of q and εv against ε1).
#   make -f Makefile.studies triaxial CONFINEMENTS="5 10" SUCTIONS="50 20"
# CONFINEMENTS  lateral stress σ3, kPa
# SUCTIONS      suctions Δu of the wet runs, kPa, on the wetting branch (paper: wetting
#               path values of its Sr table); every confinement also gets a dry run
# TRIAXIAL_SET  extra key=value overrides for every run of the campaign, e.g.
#               TRIAXIAL_SET=loading.max_axial_strain=0.05 (the runs are identical up to
#               the end strain, so peaks that come earlier do not change); each reaches
#               the solver as one quoted argument, as written
# Run ids: sigma3-<σ3>kPa_dry and sigma3-<σ3>kPa_suction-<Δu>kPa_wetting.
CONFINEMENTS ?= 5 10 20
SUCTIONS     ?= 5000 3000 80 50 30 20
TRIAXIAL_SET ?=
$(call check,CONFINEMENTS SUCTIONS,kpa)
$(call check,TRIAXIAL_SET,set)
triaxial_set := $(foreach o,$(TRIAXIAL_SET),--set $(call sq,$(o)))

TRIAXIAL := $(RUNS)/triaxial
OUTPUT_DIRS += $(TRIAXIAL)

$(foreach c,$(CONFINEMENTS),$(eval $(call run_rules,$(TRIAXIAL)/sigma3-$(c)kPa_dry,\
  $(call dry_overrides,$(c)) $(triaxial_set),$(SAMPLE),triaxial)))
$(foreach c,$(CONFINEMENTS),$(foreach s,$(SUCTIONS),$(eval $(call run_rules,\
  $(TRIAXIAL)/sigma3-$(c)kPa_suction-$(s)kPa_wetting,$(call wet_overrides,$(s),wetting,$(c)) $(triaxial_set),\
  $(SAMPLE),triaxial))))
$(eval $(call campaign_scenes,triaxial))

.PHONY: triaxial
triaxial: $(TRIAXIAL)/summary.txt $(TRIAXIAL)/tables/campaign.json
	@cat $<
CAMPAIGNS += triaxial

$(TRIAXIAL)/summary.txt: $(addsuffix /run.h5,$(RUNS_triaxial)) | $(POST)
	$(POST) summary --sample $(SAMPLE)/run.h5 $^ > $@.part && mv $@.part $@

# The campaign's tables (docs/post-processing.md): peaks per run, an envelope per state,
# c, K_m and <Fcap> at peak against Sr. campaign.json is written last.
$(TRIAXIAL)/tables/campaign.json: $(addsuffix /run.h5,$(RUNS_triaxial)) | $(POST)
	$(POST) campaign $^ --out $(@D) -q

# Figures from the run series, one set per confinement: q and εv against ε1 for the dry
# and every wet run, and K_m against ε1 during compression for the wet runs.
triaxial_at = $(TRIAXIAL)/sigma3-$(1)kPa_dry $(call triaxial_wet_at,$(1))
triaxial_wet_at = $(foreach s,$(SUCTIONS),$(TRIAXIAL)/sigma3-$(1)kPa_suction-$(s)kPa_wetting)
triaxial_wet_labels := $(foreach s,$(SUCTIONS),--label 'suction $(s) kPa')
define triaxial_figures
$(FIGURES)/triaxial-q-eps1_sigma3-$(1)kPa.png: $(addsuffix /run.h5,$(call triaxial_at,$(1))) | $$(RENDER)
	@mkdir -p $$(@D)
	$$(RENDER) curves $$^ --x eps1 --y q --label dry $(triaxial_wet_labels) \
	  --title 'Deviator stress, sigma3 = $(1) kPa' -o $$@
$(FIGURES)/triaxial-epsv-eps1_sigma3-$(1)kPa.png: $(addsuffix /run.h5,$(call triaxial_at,$(1))) | $$(RENDER)
	@mkdir -p $$(@D)
	$$(RENDER) curves $$^ --x eps1 --y eps_v --label dry $(triaxial_wet_labels) \
	  --title 'Volumetric strain, sigma3 = $(1) kPa' -o $$@
TRIAXIAL_FIGURES += $(FIGURES)/triaxial-q-eps1_sigma3-$(1)kPa.png \
  $(FIGURES)/triaxial-epsv-eps1_sigma3-$(1)kPa.png
ifneq ($(SUCTIONS),)
$(FIGURES)/triaxial-Km-eps1_sigma3-$(1)kPa.png: $(addsuffix /run.h5,$(call triaxial_wet_at,$(1))) | $$(RENDER)
	@mkdir -p $$(@D)
	$$(RENDER) curves $$^ --x eps1 --y menisci_per_particle $(triaxial_wet_labels) \
	  --title 'Menisci per grain during compression, sigma3 = $(1) kPa' -o $$@
TRIAXIAL_FIGURES += $(FIGURES)/triaxial-Km-eps1_sigma3-$(1)kPa.png
endif
endef
$(foreach c,$(CONFINEMENTS),$(eval $(call triaxial_figures,$(c))))

# Figures from the tables: Mohr circles at peak with each state's envelope; cohesion
# (free Φ and Φ fixed to the dry value), K_m at peak and mean capillary force at peak
# against Sr.
TRIAXIAL_TABLES := $(TRIAXIAL)/tables
$(FIGURES)/triaxial-mohr.png: $(TRIAXIAL_TABLES)/campaign.json | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) mohr --circles $(<D)/peaks.csv --envelopes $(<D)/envelopes.csv \
	  --title 'Mohr circles at peak and Mohr-Coulomb envelopes' -o $@
$(FIGURES)/triaxial-cohesion-Sr.png: $(TRIAXIAL_TABLES)/campaign.json | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $(<D)/cohesion_vs_Sr.csv --x Sr_percent --y c_Pa,c_fixed_phi_Pa \
	  --y-label 'apparent cohesion c (kPa)' \
	  --title 'Apparent cohesion against degree of saturation' -o $@
$(FIGURES)/triaxial-Km-peak-Sr.png: $(TRIAXIAL_TABLES)/campaign.json | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $(<D)/Km_peak_vs_Sr.csv --x Sr_percent --y Km_peak --group branch \
	  --title 'Menisci per grain at peak against degree of saturation' -o $@
$(FIGURES)/triaxial-Fcap-Sr.png: $(TRIAXIAL_TABLES)/campaign.json | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $(<D)/Fcap_peak_vs_Sr.csv --x Sr_percent --y mean_Fcap_peak_N --group branch \
	  --title 'Mean capillary force at peak against degree of saturation' -o $@
ifneq ($(SUCTIONS),)
TRIAXIAL_FIGURES += $(addprefix $(FIGURES)/triaxial-,mohr.png cohesion-Sr.png Km-peak-Sr.png Fcap-Sr.png)
else
TRIAXIAL_FIGURES += $(FIGURES)/triaxial-mohr.png
endif

.PHONY: triaxial-figures
triaxial-figures: $(TRIAXIAL_FIGURES)
triaxial: triaxial-figures
