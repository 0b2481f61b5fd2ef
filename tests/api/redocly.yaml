# The lint CI runs on docs/openapi.yaml (tests/api/lint.mjs): Redocly's
# recommended ruleset, every rule as it ships (none switched off).
extends:
  - recommended
