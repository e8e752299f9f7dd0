"""The paper's figures drawn from a tailsweep sweep file, one module per kind
of figure; tools/tailsweep_figures.py is the entry point."""
