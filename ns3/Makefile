# Builds the ns-3 side of --link ns3 against Debian's ns-3 3.37 (libns3-dev), found by pkg-config.
# Debian's .pc files carry a stray "-I/usr\;" (a CMake list separator): it is filtered out.
MODULES := ns3-core ns3-network ns3-mobility ns3-propagation ns3-spectrum ns3-wifi
CXXFLAGS ?= -O2
CXXFLAGS += -std=c++17 -Wall -Wextra $(filter-out -I/usr\;,$(shell pkg-config --cflags $(MODULES)))
LDLIBS := $(shell pkg-config --libs $(MODULES))
OUT ?= ../target/ns3

$(OUT)/radio-lockstep: radio-lockstep.cc Makefile
	mkdir -p $(OUT)
	$(CXX) $(CXXFLAGS) -o $@.tmp $< $(LDLIBS)
	mv -f $@.tmp $@

.PHONY: clean
clean:
	rm -f $(OUT)/radio-lockstep
