"""Trained CNN weights (package data), written by errand train-detector."""
