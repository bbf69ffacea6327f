"""Perception to facts (depth and segmentation to a voxel map and instance table); built in a later issue."""
