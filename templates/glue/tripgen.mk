# tripgen.mk: regenerate a robot's C kinematics as part of a Make build.
#
#   TRIPGEN ?= tripgen
#   include $(or $(shell $(TRIPGEN) glue make 2>/dev/null),$(error tripgen: '$(TRIPGEN)' not found: pip install tripgen, or set TRIPGEN=/path/to/venv/bin/tripgen))
#   $(eval $(call tripgen_generate,<prefix>,<model>,<out dir>,<extra tripgen args>,<model files>))
#
# then $(<prefix>_SOURCES) are the .c files to compile (add -Wno-unused-parameter for the
# *_kernels.c file when you use -Wextra) and $(<prefix>_INCLUDE) the include directory.  The code is
# regenerated when a model file or tripgen itself changes; tripgen rewrites only changed files.
# Nothing here becomes the default goal: the first target of your Makefile stays it.
TRIPGEN ?= tripgen
TRIPGEN_DEPS := $(shell $(TRIPGEN) glue deps 2>/dev/null)
ifeq ($(strip $(TRIPGEN_DEPS)),)
$(error tripgen: '$(TRIPGEN) glue deps' failed: install tripgen (pip install tripgen) or set TRIPGEN=/path/to/venv/bin/tripgen)
endif

define tripgen_generate
_tripgen_goal := $$(.DEFAULT_GOAL)
$(3)/.tripgen-stamp: $(5) $$(TRIPGEN_DEPS)
	$$(TRIPGEN) generate $(2) --name $(1) --out $(3) $(4)
	@touch $$@
$(1)_SOURCES := $(3)/$(1).c $(3)/$(1)_kernels.c $(3)/$(1)_rt_util.c $(3)/$(1)_rt_closed.c \
                $(3)/$(1)_rt_closure.c $(3)/$(1)_rt_ik.c $(3)/$(1)_rt_math.c
$$($(1)_SOURCES) $(3)/$(1).h $(3)/$(1)_kernels.h $(3)/$(1)_rt.h $(3)/$(1)_rt_config.h: $(3)/.tripgen-stamp
$(1)_INCLUDE := $(3)
.DEFAULT_GOAL := $$(_tripgen_goal)
endef
