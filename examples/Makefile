# Build the C examples into examples/build/ (make -C examples).
CC     ?= cc
CFLAGS ?= -O2 -std=c99 -Wall -Wextra

all: build/bresenham3d build/libnearest.so build/libfloatline.so

build/bresenham3d: bresenham3d.c
	mkdir -p build
	$(CC) $(CFLAGS) -o $@ $<

build/libnearest.so: libnearest.c
	mkdir -p build
	$(CC) $(CFLAGS) -shared -fPIC -o $@ $<

build/libfloatline.so: libfloatline.c
	mkdir -p build
	$(CC) $(CFLAGS) -shared -fPIC -o $@ $< -lm

clean:
	rm -rf build

.PHONY: all clean
