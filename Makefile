# Two entry points for a fresh Debian 12 machine (run as root):
#   make demo   set everything up, then run a headless simulated teleoperation session
#   make test   set everything up, then run the unit tests (pytest) and integration tests (rostest)
# Every step is idempotent: a second run only checks and takes seconds.
SHELL := /bin/bash
ROOT := $(CURDIR)
VENV := $(ROOT)/.venv
STAMPS := $(ROOT)/.make
# Debian's python3 must be the one on PATH (catkin_pkg, PyKDL, rospy live there); the venv wraps it.
ENV := source $(ROOT)/tools/env.sh

APT_PACKAGES := $(shell grep -v '^\#' apt-packages.txt)
CATKIN_SOURCES := $(wildcard src/*/package.xml src/*/CMakeLists.txt src/*/setup.py src/*/msg/*.msg src/*/srv/*.srv)

.PHONY: all setup apt venv build demo test unit integration bench clean
all: test

setup: apt venv build

apt:
	@missing=$$(dpkg-query -W -f='$${db:Status-Abbrev} $${Package}\n' $(APT_PACKAGES) 2>/dev/null | awk '$$1!="ii"{print $$2}'; \
	  for p in $(APT_PACKAGES); do dpkg-query -W -f='$${Package}\n' $$p >/dev/null 2>&1 || echo $$p; done); \
	missing=$$(echo $$missing | tr ' ' '\n' | sort -u | tr '\n' ' '); \
	if [ -n "$${missing// /}" ]; then \
	  echo "[setup] installing Debian packages: $$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null; \
	else echo "[setup] Debian packages present"; fi

venv: apt $(STAMPS)/venv

$(STAMPS)/venv: requirements.txt requirements-nodeps.txt constraints.txt
	@echo "[setup] creating virtual environment $(VENV)"
	@test -x $(VENV)/bin/python3 || /usr/bin/python3 -m venv --system-site-packages $(VENV)
	@$(VENV)/bin/pip install -q --disable-pip-version-check -c constraints.txt -r requirements.txt
	@$(VENV)/bin/pip install -q --disable-pip-version-check --no-deps -c constraints.txt -r requirements-nodeps.txt
	@mkdir -p $(STAMPS) && touch $@

build: venv $(STAMPS)/build

$(STAMPS)/build: $(CATKIN_SOURCES)
	@echo "[setup] catkin_make"
	@PATH=/usr/bin:$$PATH catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=OFF >$(ROOT)/.catkin_make.log 2>&1 \
	  || { tail -40 $(ROOT)/.catkin_make.log; echo "[setup] catkin_make failed (full log: .catkin_make.log)"; exit 1; }
	@mkdir -p $(STAMPS) && touch $@

demo: build
	@$(ENV) && python3 tools/demo.py

unit: build
	@$(ENV) && python3 -m pytest -q tests/unit

integration: build
	@$(ENV) && bash tests/integration/run.sh

test: build
	@$(ENV) && python3 -m pytest -q tests/unit && bash tests/integration/run.sh

bench: build
	@$(ENV) && for b in bench/bench_*.py; do echo "== $$b"; python3 $$b || exit 1; done

clean:
	rm -rf build devel .make .venv .catkin_make.log
