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
# the names of a generated folder's files, PREFIX for its --name: tripgen says them
TRIPGEN_SOURCE_NAMES := $(shell $(TRIPGEN) glue sources 2>/dev/null)
TRIPGEN_HEADER_NAMES := $(shell $(TRIPGEN) glue headers 2>/dev/null)
ifeq ($(strip $(TRIPGEN_SOURCE_NAMES)),)
$(error tripgen: '$(TRIPGEN) glue sources' failed: use the glue of that tripgen ($(TRIPGEN) glue make))
endif

define tripgen_generate
_tripgen_goal := $$(.DEFAULT_GOAL)
$(3)/.tripgen-stamp: $(5) $$(TRIPGEN_DEPS)
	$$(TRIPGEN) generate $(2) --name $(1) --out $(3) $(4)
	@touch $$@
$(1)_SOURCES := $$(addprefix $(3)/,$$(subst PREFIX,$(1),$$(TRIPGEN_SOURCE_NAMES)))
$$($(1)_SOURCES) $$(addprefix $(3)/,$$(subst PREFIX,$(1),$$(TRIPGEN_HEADER_NAMES))): $(3)/.tripgen-stamp
$(1)_INCLUDE := $(3)
.DEFAULT_GOAL := $$(_tripgen_goal)
endef
