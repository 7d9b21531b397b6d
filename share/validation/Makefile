# The reference study, end to end: a 200,000 DWT tanker moored at an open
# berth in 22.68 m of water (van Oortmerssen 1976).
#
#   make -f share/validation/Makefile OUT=build/study BIN=build/tools
#
# BIN is where the tools are (default: on PATH); OUT receives every product.
# Today the chain is: import the frequency-domain data, compute the radiation
# impulse responses, print a summary.
# Later steps (impulse responses, waves, time-domain runs, spectra, the
# comparison with the model tests) are added here as their tools land.

SELF := $(abspath $(lastword $(MAKEFILE_LIST)))
HERE := $(dir $(SELF))
DATA := $(HERE)../data/tanker-hams
OUT  ?= study
BIN  ?=
tool  = $(if $(BIN),$(BIN)/$(1),$(1))
# products are remade when the recipe or (with BIN) the tools change
TOOLS := $(if $(BIN),$(BIN)/wamit2db $(BIN)/hdb $(BIN)/irf) $(SELF)

# The study's environment (van Oortmerssen 1976): sea water, 22.68 m deep.
RHO   := 1025
G     := 9.80665
DEPTH := 22.68

.PHONY: all summary clean
all: summary

# HAMS computed its zero- and infinite-frequency rows without the sea bed
# (they equal a deep-water run; see $(DATA)/README.md), so they are dropped
# here rather than passed on as finite-depth limits.
$(OUT)/tanker.hdb: $(DATA)/Buoy.1 $(DATA)/Buoy.3 $(DATA)/Buoy.hst $(TOOLS)
	@mkdir -p $(OUT)
	$(call tool,wamit2db) -q --writer hams --rho $(RHO) --g $(G) --depth $(DEPTH) $(DATA)/Buoy \
	    | $(call tool,hdb) rm -o $@ hydro/added_mass_zero hydro/added_mass_inf

# Radiation impulse responses; A(inf), dropped above, is estimated by the
# Ogilvie relation.  irf's report (accuracy checks, memory lengths) is kept.
$(OUT)/tanker-irf.hdb: $(OUT)/tanker.hdb $(TOOLS)
	$(call tool,irf) -o $@ $< 2> $(OUT)/irf.log || { cat $(OUT)/irf.log; exit 1; }

$(OUT)/summary.txt: $(OUT)/tanker-irf.hdb $(TOOLS)
	{ $(call tool,hdb) summary $<; echo; echo "impulse responses:"; \
	  sed 's/^/  /' $(OUT)/irf.log; } > $@

summary: $(OUT)/summary.txt
	@cat $<

clean:
	rm -f $(OUT)/tanker.hdb $(OUT)/tanker-irf.hdb $(OUT)/irf.log $(OUT)/summary.txt
