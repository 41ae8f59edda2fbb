# tests for unit/sweep: the runner against tpjb sweep
