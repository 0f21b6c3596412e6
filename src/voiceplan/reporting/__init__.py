"""Figures and tables for reports/ (what people look at)."""
