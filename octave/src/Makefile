# Builds the MEX functions of the Octave package against an installed
# libfmatrix, found by pkg-config (run by `pkg install`).
MKOCTFILE ?= mkoctfile
PKG_CONFIG ?= pkg-config

FM_CFLAGS := $(shell $(PKG_CONFIG) --cflags fmatrix)
FM_LIBS := $(shell $(PKG_CONFIG) --libs fmatrix)
FM_LIBDIR := $(shell $(PKG_CONFIG) --variable=libdir fmatrix)

FUNCTIONS := fm_estimate fm_synth fm_epipoles fm_epipolar_lines fm_distances \
             fm_closest_singular fm_from_projections fm_from_motion \
             fm_options fm_version fm_diff

all: check-libfmatrix $(FUNCTIONS:=.mex)

check-libfmatrix:
	@$(PKG_CONFIG) --exists fmatrix || { \
	  echo "fmatrix: libfmatrix not found by pkg-config: install libfm first"; \
	  exit 1; }

fm_mex.o: fm_mex.c fm_mex.h
	CFLAGS="-std=c99" $(MKOCTFILE) --mex -c $(FM_CFLAGS) fm_mex.c -o $@

%.mex: %.c fm_mex.o
	CFLAGS="-std=c99" $(MKOCTFILE) --mex -o $@ $(FM_CFLAGS) $< fm_mex.o \
	  $(FM_LIBS) -Wl,-rpath,$(FM_LIBDIR)

clean:
	rm -f *.o *.mex

.PHONY: all check-libfmatrix clean
