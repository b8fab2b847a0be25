# GitHub Pages: the labs in a browser (./texmap web), published for the
# course from the student copy. export-student writes this file to
# .github/workflows/ beside texmap-grade.yml. Turn it on in the repository's
# settings (Pages, source: GitHub Actions); it then runs on each push to
# main. The site holds what the copy holds: the labs, the visible goldens
# and cases, never a solution.
name: texmap pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: read
  pages: write
  id-token: write
concurrency:
  group: texmap-pages
  cancel-in-progress: true
jobs:
  build:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 30
    steps:
      - name: Check out the course's copy
        uses: actions/checkout@v4
      - name: Build the site (installs the packages, builds with Emscripten)
        run: ./texmap web
      - name: Hand the site to Pages
        uses: actions/upload-pages-artifact@v3
        with:
          path: build/web
  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - name: Publish
        id: deployment
        uses: actions/deploy-pages@v4
