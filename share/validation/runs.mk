# runs.mk -- the reference study's set: ten seeds x three headings of the
# tanker at its berth, one moorstep run per invocation, spread over cores by
# make -j.  Usage (from the repository root, after building into build/):
#
#   make -f share/validation/runs.mk -j8 [B=build/tools] [OUT=runs] [MOORFLAGS=...]
#
# Every run is OUT/h<heading>-s<seed>.hdb; `make -f ... clean` removes OUT.
# The hydrodynamics (wamit2db | irf) are made once; each heading's waves
# and second-order loads once; each seed redraws the phases in moorstep.
# HYDRO=FILE.hdb takes the hydrodynamics with their impulse responses from
# that database instead (bem.mk's radiation-irf.hdb: `make -f bem.mk moored`).
B ?= build/tools
OUT ?= runs
TOP := $(dir $(lastword $(MAKEFILE_LIST)))../..
DATA ?= $(TOP)/tests/data/wamit/mss-tanker/tanker
BERTH ?= $(TOP)/share/berth/tanker-berth.yaml
HEADINGS ?= 180 135 90
SEEDS ?= 1 2 3 4 5 6 7 8 9 10
MOORFLAGS ?=
HYDRO ?=

RUNS := $(foreach h,$(HEADINGS),$(foreach s,$(SEEDS),$(OUT)/h$(h)-s$(s).hdb))

all: $(RUNS)

$(OUT)/hydro.hdb: $(HYDRO)
	mkdir -p $(OUT)
ifeq ($(HYDRO),)
	$(B)/wamit2db -q $(DATA) | $(B)/irf -q > $@.tmp && mv $@.tmp $@
else
	cp $(HYDRO) $@.tmp && mv $@.tmp $@
endif

$(OUT)/waves-h%.hdb: $(OUT)/hydro.hdb
	$(B)/spec-bin -q --spectrum jonswap --hs 2.6 --tp 10 --bins 15 \
	    --range 0.425:1.125 --heading $* --seed 1 $< | $(B)/qtf-newman -q > $@.tmp && mv $@.tmp $@

# h<heading>-s<seed>.hdb from waves-h<heading>.hdb
.SECONDEXPANSION:
$(OUT)/h%.hdb: $(OUT)/waves-h$$(firstword $$(subst -s, ,$$*)).hdb
	$(B)/moorstep -q $(MOORFLAGS) --berth $(BERTH) --seed $(lastword $(subst -s, ,$*)) $< -o $@

clean:
	rm -rf $(OUT)

.PHONY: all clean
.DELETE_ON_ERROR:
.SECONDARY:
