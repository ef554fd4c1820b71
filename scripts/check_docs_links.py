#!/usr/bin/env python3
"""Fails on a Markdown link, in README.md, CHANGELOG.md or docs/**/*.md, to a file that does not
exist or to a heading (#anchor, GitHub's slugs) that the target does not have.
usage: check_docs_links.py [ROOT]   (default: the repository root)"""
import os
import re
import sys

LINK = re.compile(r'(?<!!)\[[^\]]*\]\(([^)\s]+)\)|!\[[^\]]*\]\(([^)\s]+)\)')


def slugs(path):
    """GitHub's heading anchors of a Markdown file: lower case, punctuation dropped, spaces to
    hyphens, repeats numbered."""
    seen, out, fence = {}, set(), False
    for line in open(path, encoding='utf-8'):
        if line.startswith('```'):
            fence = not fence
        m = None if fence else re.match(r'^#{1,6} +(.*?) *#* *$', line)
        if not m:
            continue
        slug = re.sub(r'[^\w\- ]', '', m.group(1).replace('`', '').lower()).replace(' ', '-')
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f'{slug}-{n}')
    return out


def pages(root):
    for name in ('README.md', 'CHANGELOG.md'):
        if os.path.exists(os.path.join(root, name)):
            yield os.path.join(root, name)
    for folder, _, files in os.walk(os.path.join(root, 'docs')):
        for f in sorted(files):
            if f.endswith('.md'):
                yield os.path.join(folder, f)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '..')
    broken, checked = [], 0
    for page in pages(root):
        text, fence = [], False
        for line in open(page, encoding='utf-8'):
            if line.startswith('```'):
                fence = not fence
            if not fence:
                text.append(line)
        for m in LINK.finditer(''.join(text)):
            target = m.group(1) or m.group(2)
            if re.match(r'^[a-z]+:', target):
                continue  # http:, https:, mailto:
            checked += 1
            file, _, anchor = target.partition('#')
            path = os.path.normpath(os.path.join(os.path.dirname(page), file)) if file else page
            where = os.path.relpath(page, root)
            if not os.path.exists(path):
                broken.append(f'{where}: {target}: no such file')
            elif anchor and path.endswith('.md') and anchor not in slugs(path):
                broken.append(f'{where}: {target}: no heading #{anchor}')
    for b in broken:
        print('check_docs_links:', b, file=sys.stderr)
    print(f'check_docs_links: {checked} links, {len(broken)} broken')
    return 1 if broken else 0


if __name__ == '__main__':
    sys.exit(main())
