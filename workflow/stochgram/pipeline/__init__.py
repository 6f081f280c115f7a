"""Workflow glue: config validation (:mod:`.config`), library-module inputs of the rules
(:mod:`.deps`) and job logging (:mod:`.logs`). Nothing in the library's core imports it."""
