# The web app: `make build` writes the static files the Python server serves; `make test` runs the
# unit tests of the pure modules (vitest) and checks the generated API types.
NPM ?= npm
STATIC := ../python/impulso/server/static

.PHONY: build test deps gen clean

node_modules/.package-lock.json: package.json package-lock.json
	$(NPM) ci --no-audit --no-fund
	touch $@

deps: node_modules/.package-lock.json

gen: deps
	$(NPM) run gen

build: deps
	$(NPM) run gen:check
	$(NPM) run build

test: deps
	$(NPM) run gen:check
	$(NPM) run typecheck
	$(NPM) test

clean:
	rm -rf node_modules $(STATIC)
