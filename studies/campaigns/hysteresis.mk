# hysteresis: the same triaxial on the drying and on the wetting branch (paper, drying vs
# wetting at Δu = 20 kPa, σ3 = 10 kPa: q_peak 30 vs 27 kPa, K_m at peak 7.4 vs 5.5).
#   make -f Makefile.studies hysteresis HYSTERESIS_SUCTION=20 HYSTERESIS_CONFINEMENT=10
# Drying: the wet stage starts from the dry sample on the drying branch, so bridges form
# at every pair closer than the rupture distance (stretched bridges); wetting: at
# contacts only. Run ids: sigma3-<σ3>kPa_suction-<Δu>kPa_<branch>.
HYSTERESIS_SUCTION     ?= 20
HYSTERESIS_CONFINEMENT ?= 10
$(call check,HYSTERESIS_SUCTION HYSTERESIS_CONFINEMENT,kpa,one)

HYSTERESIS := $(RUNS)/hysteresis
OUTPUT_DIRS += $(HYSTERESIS)
$(foreach b,drying wetting,$(eval $(call run_rules,\
  $(HYSTERESIS)/sigma3-$(HYSTERESIS_CONFINEMENT)kPa_suction-$(HYSTERESIS_SUCTION)kPa_$(b),\
  $(call wet_overrides,$(HYSTERESIS_SUCTION),$(b),$(HYSTERESIS_CONFINEMENT)),$(SAMPLE),hysteresis)))
$(eval $(call campaign_scenes,hysteresis))

.PHONY: hysteresis
hysteresis: $(HYSTERESIS)/summary.txt $(HYSTERESIS)/tables/campaign.json
	@cat $< $(HYSTERESIS)/tables/drying_wetting.csv
CAMPAIGNS += hysteresis

$(HYSTERESIS)/summary.txt: $(addsuffix /run.h5,$(RUNS_hysteresis)) | $(POST)
	$(POST) summary --sample $(SAMPLE)/run.h5 $^ > $@.part && mv $@.part $@

# One state per branch gives no envelope of its own: as in the paper, the cohesion of
# each branch is read with Φ fixed to the dry value, so the dry triaxials of the triaxial
# campaign (the dry envelope) are part of this table. drying_wetting.csv holds the
# c ratio against the K_m-at-peak ratio (paper: 1.3 against 1.34).
HYSTERESIS_DRY := $(foreach c,$(CONFINEMENTS),$(TRIAXIAL)/sigma3-$(c)kPa_dry/run.h5)
$(HYSTERESIS)/tables/campaign.json: $(addsuffix /run.h5,$(RUNS_hysteresis)) $(HYSTERESIS_DRY) | $(POST)
	$(POST) campaign $^ --out $(@D) -q

# Figures: q and K_m against ε1 on both branches, and the bridge network of each branch
# after the wet stage (drying: stretched bridges between separated grains; wetting:
# bridges at contacts only), as a slab through the middle of the sample.
HYSTERESIS_RUNS := $(addsuffix /run.h5,$(RUNS_hysteresis))
HYSTERESIS_TITLE := sigma3 = $(HYSTERESIS_CONFINEMENT) kPa, suction $(HYSTERESIS_SUCTION) kPa
$(FIGURES)/hysteresis-q-eps1.png: $(HYSTERESIS_RUNS) | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) curves $^ --x eps1 --y q --label drying --label wetting \
	  --title 'Deviator stress, $(HYSTERESIS_TITLE)' -o $@
$(FIGURES)/hysteresis-Km-eps1.png: $(HYSTERESIS_RUNS) | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) curves $^ --x eps1 --y menisci_per_particle --label drying --label wetting \
	  --title 'Menisci per grain, $(HYSTERESIS_TITLE)' -o $@
$(FIGURES)/hysteresis-network-%.png: \
  $(HYSTERESIS)/sigma3-$(HYSTERESIS_CONFINEMENT)kPa_suction-$(HYSTERESIS_SUCTION)kPa_%/run.h5 | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) network $< --snapshot $$($(RENDER) network $< --list | awk '$$1 ~ /_wet$$/ {print $$1}') \
	  --slab-thickness 0.25 --particle-opacity 0.35 --caption '$* branch, $(HYSTERESIS_TITLE)' --out $@
# The drying/wetting comparison: cohesion ratio (Φ fixed to the dry value) against the
# ratio of K_m at peak, beside the paper's point (1.34, 1.3).
$(HYSTERESIS)/tables/paper_reference.csv:
	@mkdir -p $(@D)
	printf 'Km_peak_ratio,c_fixed_phi_ratio\n1.34,1.3\n' > $@.part && mv $@.part $@
$(FIGURES)/hysteresis-ratios.png: $(HYSTERESIS)/tables/campaign.json \
  $(HYSTERESIS)/tables/paper_reference.csv | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $(<D)/drying_wetting.csv $(<D)/paper_reference.csv --x Km_peak_ratio \
	  --y c_fixed_phi_ratio --points --label pendular --label 'paper (Scholtes et al. 2009)' \
	  --title 'Drying / wetting: cohesion ratio against K_m-at-peak ratio' -o $@
HYSTERESIS_FIGURES := $(addprefix $(FIGURES)/hysteresis-,q-eps1.png Km-eps1.png \
  network-drying.png network-wetting.png ratios.png)

.PHONY: hysteresis-figures
hysteresis-figures: $(HYSTERESIS_FIGURES)
hysteresis: hysteresis-figures
