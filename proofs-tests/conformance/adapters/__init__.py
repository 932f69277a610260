"""One module per library, `<name>_adapter.py`: `NAME`, `version()` and `functions()`, a map from
`(group, quantity)` to a function of the vector's inputs (keyword arguments, lists of floats)
returning the output in the files' layout (`docs/conformance.md`). Importing the module raises
ImportError when its library is not installed."""
