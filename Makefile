# Set-up is part of every target: the first run builds .venv from a Python >= 3.12 (tools/make-venv finds one, or
# name it with PYTHON=...), later runs reuse it until pyproject.toml changes.
VENV := .venv
STAMP := $(VENV)/.installed
# RL-Zoo SB3 experts in the Hub layout (<dir>/sb3/<algo>-<env>/); without them, experts come from the Hub.
SWARMBC_EXPERTS_DIR ?= $(wildcard $(abspath ../shared/experts))
export SWARMBC_EXPERTS_DIR

.PHONY: demo test test-fast bench reproduce report venv

$(STAMP): pyproject.toml tools/make-venv
	tools/make-venv
	touch $@

venv: $(STAMP)

## The main job: record Hopper demos, train with lerobot-train, evaluate with lerobot-eval, print a table.
## ARGS="--full" for the paper-sized run.
demo: $(STAMP)
	$(VENV)/bin/swarmbc-demo $(ARGS)

## All tests, offline.
test: $(STAMP)
	HF_HUB_OFFLINE=1 $(VENV)/bin/python -m pytest $(ARGS)

## The tests without the full-length expert rollouts.
test-fast: $(STAMP)
	HF_HUB_OFFLINE=1 $(VENV)/bin/python -m pytest -m "not slow" $(ARGS)

## Speed ratios (eval/bench.py); ARGS="--quick" for a one-minute run.
bench: $(STAMP)
	HF_HUB_OFFLINE=1 $(VENV)/bin/python eval/bench.py $(ARGS)

## The paper's experiments (hours on 2 cores; resumable), then the tables and plots in eval/results/.
reproduce: $(STAMP)
	HF_HUB_OFFLINE=1 $(VENV)/bin/python eval/reproduce.py $(ARGS)
	$(VENV)/bin/python eval/report.py

report: $(STAMP)
	$(VENV)/bin/python eval/report.py
