# Tests that compile generated headers (owned by the codegen tests).
