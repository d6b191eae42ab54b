"""Scenario files: YAML with line tracking, extends/variants/--set, the schema, checks by subject, assembly."""
