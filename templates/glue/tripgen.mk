# tripgen.mk: regenerate a robot's C kinematics as part of a Make build.
#
#   include $(shell tripgen glue make)
#   $(eval $(call tripgen_generate,<prefix>,<model>,<out dir>,<extra tripgen args>,<model files>))
#
# then $(<prefix>_SOURCES) are the .c files to compile (add -Wno-unused-parameter for the
# *_kernels.c file when you use -Wextra) and $(<prefix>_INCLUDE) the include directory.  The code is
# regenerated when a model file or tripgen itself changes; tripgen rewrites only changed files.
TRIPGEN ?= tripgen
TRIPGEN_DEPS := $(shell $(TRIPGEN) glue deps)

define tripgen_generate
$(3)/.tripgen-stamp: $(5) $$(TRIPGEN_DEPS)
	$$(TRIPGEN) generate $(2) --name $(1) --out $(3) $(4)
	@touch $$@
$(1)_SOURCES := $(3)/$(1).c $(3)/$(1)_kernels.c $(3)/$(1)_rt_util.c $(3)/$(1)_rt_closure.c \
                $(3)/$(1)_rt_ik.c $(3)/$(1)_rt_math.c
$$($(1)_SOURCES) $(3)/$(1).h $(3)/$(1)_kernels.h $(3)/$(1)_rt.h $(3)/$(1)_rt_config.h: $(3)/.tripgen-stamp
$(1)_INCLUDE := $(3)
endef
