"""The slope of uniform thickness (section IV of the paper) and the shaken layer."""
