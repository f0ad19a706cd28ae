# swcc: soil-water characteristic curve, one suction path per hydraulic branch from the
# scale's compacted sample under the confinement of the base scene (paper: "Hydraulic
# properties", Sr from 0 to ~15% for Δu from about 20 kPa to 5 MPa).
#   make -f Makefile.studies swcc SWCC_RANGE="5000 20" SWCC_LEVELS=12
# Wetting: decreasing suction from SWCC_HIGH to SWCC_LOW starting dry (menisci form at
# contacts); drying: increasing suction from SWCC_LOW to SWCC_HIGH starting from the
# drying-branch state (bridges at every pair within the rupture distance). Levels are
# log-spaced; each is equilibrated and recorded as one row of /suction_path in run.h5.
SWCC_HIGH   ?= 5000
SWCC_LOW    ?= 20
SWCC_LEVELS ?= 12
$(call check,SWCC_HIGH SWCC_LOW,kpa,one)
$(call check,SWCC_LEVELS,count,one)

SWCC := $(RUNS)/swcc
OUTPUT_DIRS += $(SWCC)
swcc_overrides = --set 'stages=["friction", "suction_path"]' --set 'capillary.branch="$(1)"' \
  --set capillary.suction=$(2)e3 --set 'capillary.path_log=[$(2)e3, $(3)e3, $(SWCC_LEVELS)]'
$(eval $(call run_rules,$(SWCC)/wetting,$(call swcc_overrides,wetting,$(SWCC_HIGH),$(SWCC_LOW)),\
  $(SAMPLE),swcc))
$(eval $(call run_rules,$(SWCC)/drying,$(call swcc_overrides,drying,$(SWCC_LOW),$(SWCC_HIGH)),\
  $(SAMPLE),swcc))
$(eval $(call campaign_scenes,swcc))

.PHONY: swcc
swcc: $(addsuffix /run.h5,$(RUNS_swcc))
CAMPAIGNS += swcc

# The curve as a table (one row per suction level and branch), and its figures: Sr and
# K_m against suction on both branches.
$(SWCC)/swcc.csv: $(addsuffix /run.h5,$(RUNS_swcc)) | $(POST)
	$(POST) swcc $^ --out $@
$(FIGURES)/swcc-Sr-suction.png: $(SWCC)/swcc.csv | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $< --x suction_Pa --y Sr_percent --group branch --xlog \
	  --title 'Soil-water characteristic curve' -o $@
$(FIGURES)/swcc-Km-suction.png: $(SWCC)/swcc.csv | $(RENDER)
	@mkdir -p $(@D)
	$(RENDER) table $< --x suction_Pa --y Km --group branch --xlog \
	  --title 'Menisci per grain against suction' -o $@
swcc: $(SWCC)/swcc.csv $(FIGURES)/swcc-Sr-suction.png $(FIGURES)/swcc-Km-suction.png
