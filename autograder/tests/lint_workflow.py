#!/usr/bin/env python3
"""Checks a GitHub Actions workflow file against the workflow syntax GitHub
documents (top-level keys, triggers, jobs, steps), with no network and no
schema download, and that every command it runs is one the student copy
documents. Exit status 1 with one line per problem.

With --repository, the workflow is the repository's own CI, whose one
command is .ci/run.

usage: lint_workflow.py [--repository] WORKFLOW.yml
"""
import re
import sys

import yaml

TOP = {"name", "run-name", "on", "permissions", "env", "defaults", "concurrency", "jobs"}
EVENTS = {"push", "pull_request", "pull_request_target", "workflow_dispatch", "schedule", "release",
          "workflow_call", "workflow_run", "repository_dispatch", "create", "delete"}
SCOPES = {"actions", "checks", "contents", "deployments", "id-token", "issues", "discussions", "packages",
          "pages", "pull-requests", "repository-projects", "security-events", "statuses"}
JOB = {"name", "needs", "runs-on", "permissions", "environment", "concurrency", "outputs", "env", "defaults",
       "if", "steps", "timeout-minutes", "strategy", "continue-on-error", "container", "services", "uses",
       "with", "secrets"}
STEP = {"id", "if", "name", "uses", "run", "shell", "with", "env", "continue-on-error", "timeout-minutes",
        "working-directory"}
USES = re.compile(r"^([A-Za-z0-9_.-]+/[A-Za-z0-9_./-]+@[A-Za-z0-9_.-]+|\./.+|docker://.+)$")
JOB_ID = re.compile(r"^[A-Za-z_][A-Za-z0-9_-]*$")
# What the student copy's README documents: the workflow runs nothing else.
COMMANDS = re.compile(r"^\./texmap (grade|render|compare|web)( |$)")
REPOSITORY_COMMANDS = re.compile(r"^bash \.ci/run$")


def lint(doc, commands=COMMANDS):
    problems = []
    if not isinstance(doc, dict):
        return ["the file is not a mapping"]
    # YAML 1.1 reads a bare `on` as true; GitHub reads it as the key "on".
    if True in doc:
        doc["on"] = doc.pop(True)
    for key in doc:
        if key not in TOP:
            problems.append(f"unknown top-level key '{key}'")
    for key in ("on", "jobs"):
        if key not in doc:
            problems.append(f"no '{key}'")
    on = doc.get("on")
    events = [on] if isinstance(on, str) else list(on) if isinstance(on, (list, dict)) else []
    for e in events:
        if e not in EVENTS:
            problems.append(f"on: unknown event '{e}'")
    perms = doc.get("permissions")
    if isinstance(perms, dict):
        for scope, level in perms.items():
            if scope not in SCOPES or level not in ("read", "write", "none"):
                problems.append(f"permissions: '{scope}: {level}'")
    elif perms is not None and perms not in ("read-all", "write-all"):
        problems.append(f"permissions: '{perms}'")
    jobs = doc.get("jobs")
    if not isinstance(jobs, dict) or not jobs:
        return problems + ["jobs: not a mapping of jobs"]
    for jid, job in jobs.items():
        where = f"jobs.{jid}"
        if not JOB_ID.match(str(jid)):
            problems.append(f"{where}: a job id must start with a letter or _ and hold only letters, digits, - and _")
        if not isinstance(job, dict):
            problems.append(f"{where}: not a mapping")
            continue
        for key in job:
            if key not in JOB:
                problems.append(f"{where}: unknown key '{key}'")
        if "uses" not in job and "runs-on" not in job:
            problems.append(f"{where}: no 'runs-on'")
        c = job.get("container")
        if c is not None and not isinstance(c, str) and not (isinstance(c, dict) and "image" in c):
            problems.append(f"{where}.container: an image name, or a mapping with 'image'")
        t = job.get("timeout-minutes")
        if t is not None and (not isinstance(t, (int, float)) or t <= 0):
            problems.append(f"{where}.timeout-minutes: a positive number")
        steps = job.get("steps")
        if "uses" not in job and (not isinstance(steps, list) or not steps):
            problems.append(f"{where}.steps: a non-empty list")
            continue
        for i, step in enumerate(steps or []):
            w = f"{where}.steps[{i}]"
            if not isinstance(step, dict):
                problems.append(f"{w}: not a mapping")
                continue
            for key in step:
                if key not in STEP:
                    problems.append(f"{w}: unknown key '{key}'")
            if ("uses" in step) == ("run" in step):
                problems.append(f"{w}: exactly one of 'uses' and 'run'")
            if "uses" in step and not USES.match(str(step["uses"])):
                problems.append(f"{w}.uses: 'owner/repo@ref', './path' or 'docker://image'")
            if "with" in step and ("uses" not in step or not isinstance(step["with"], dict)):
                problems.append(f"{w}.with: a mapping, and only beside 'uses'")
            if "run" in step:
                for line in str(step["run"]).splitlines():
                    line = line.strip()
                    if line and not commands.match(line):
                        problems.append(f"{w}.run: '{line}' is no command the student copy documents"
                                        if commands is COMMANDS else f"{w}.run: '{line}' is not bash .ci/run")
            for value in step.values():
                text = str(value)
                if text.count("${{") != text.count("}}"):
                    problems.append(f"{w}: an unclosed ${{{{ }}}} expression")
    return problems


def main():
    args = sys.argv[1:]
    repository = args[:1] == ["--repository"]
    args = args[1:] if repository else args
    if len(args) != 1:
        print(__doc__.strip().splitlines()[-1], file=sys.stderr)
        return 2
    path = args[0]
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        print(f"{path}: {e}")
        return 1
    problems = lint(doc, REPOSITORY_COMMANDS if repository else COMMANDS)
    for p in problems:
        print(f"{path}: {p}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
