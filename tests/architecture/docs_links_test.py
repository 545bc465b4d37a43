#!/usr/bin/env python3
"""Every reference into the documentation resolves.

1. Each relative Markdown link [text](path#anchor) of a tracked .md file names an existing file,
   and its anchor (if any) one of that file's headings, slugged as GitHub does.
2. Each section citation "docs/NAME.md §N" or "NAME §N" (NAME a page of docs/) in any tracked
   text file, and "facts §N" in a file that declares what it cites as "facts", names a numbered
   heading of that page ("## 5.", "### 10.4c", …).

Usage: docs_links_test.py SOURCE_DIR. Prints each broken reference; exit status 1 if any."""
import os
import re
import subprocess
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "."
os.chdir(root)


def tracked_files():
    try:
        out = subprocess.run(["git", "ls-files", "-z"], capture_output=True, check=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        found = []
        for d, dirs, files in os.walk("."):
            dirs[:] = [x for x in dirs if x not in (".git", "build", "node_modules")]
            found += [os.path.relpath(os.path.join(d, f)) for f in files]
        return found


def read_text(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except (UnicodeDecodeError, OSError):
        return None


def headings(text):
    """[(heading text)] of a Markdown page, outside fenced code."""
    result, fenced = [], False
    for line in text.splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced:
            m = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                result.append(m.group(1))
    return result


def slugs(text):
    seen, result = {}, set()
    for h in headings(text):
        s = re.sub(r"[^\w\- ]", "", h.lower()).replace(" ", "-")
        n = seen.get(s, 0)
        seen[s] = n + 1
        result.add(s if n == 0 else f"{s}-{n}")
    return result


def section_numbers(text):
    numbers = set()
    for h in headings(text):
        m = re.match(r"(\d+[a-z]?(?:\.\d+[a-z]?)*)\.?(\s|$)", h)
        if m:
            numbers.add(m.group(1))
    return numbers


files = [f for f in tracked_files() if "node_modules/" not in f and os.path.isfile(f)]
docs = {os.path.basename(f)[:-3]: f for f in files if f.startswith("docs/") and f.endswith(".md")
        and "/" not in f[5:]}
doc_text = {name: read_text(path) for name, path in docs.items()}
doc_numbers = {name: section_numbers(t) for name, t in doc_text.items()}
broken = []

# 1. Markdown links.
link = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
for f in files:
    if not f.endswith(".md"):
        continue
    text = read_text(f)
    if text is None:
        continue
    for lineno, line in enumerate(text.splitlines(), 1):
        for target in link.findall(line):
            if re.match(r"[a-z]+:", target):
                continue  # http:, https:, mailto:
            path, _, anchor = target.partition("#")
            dest = os.path.normpath(os.path.join(os.path.dirname(f), path)) if path else f
            if not os.path.exists(dest):
                broken.append(f"{f}:{lineno}: link to a missing file: {target}")
                continue
            if anchor and dest.endswith(".md"):
                if anchor not in slugs(read_text(dest) or ""):
                    broken.append(f"{f}:{lineno}: no heading for #{anchor} in {dest}")

# 2. Section citations.
names = "|".join(sorted(map(re.escape, docs), key=len, reverse=True))
citation = re.compile(r"(?<![\w/-])(?:docs/)?(" + names + r"|facts)(?:\.md)?\]?\)?,?\s+§\s?(\d+[a-z]?(?:\.\d+[a-z]?)*)")
alias = re.compile(r"(povray-facts|cycles-facts)\.md[^\"]{0,120}?cited\s+as\s+\"facts", re.S)
for f in files:
    text = read_text(f)
    if text is None or "§" not in text:
        continue
    m = alias.search(text)
    facts = m.group(1) if m else None
    for lineno, line in enumerate(text.splitlines(), 1):
        for name, number in citation.findall(line):
            if name == "facts":
                if facts is None:
                    continue  # a word, not a citation: no page is declared
                name = facts
            if name not in doc_numbers or number not in doc_numbers[name]:
                broken.append(f"{f}:{lineno}: docs/{name}.md has no section {number}")

for b in broken:
    print(b)
if broken:
    sys.exit(1)
print(f"docs links: every link and section citation resolves ({len(files)} files)")
