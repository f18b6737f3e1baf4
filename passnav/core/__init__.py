"""The bottom layer: the error type, strict pydantic models, YAML and atomic file writes.

Imports nothing else from passnav.
"""
