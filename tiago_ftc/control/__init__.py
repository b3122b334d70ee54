"""Runtime control laws, observers and estimators as symbolic CasADi blocks."""
