"""The ``Predictor`` interface and everything behind ``--model``: physics baselines, learned
predictors, the predictor table and registry, forecasts past a file's end."""
