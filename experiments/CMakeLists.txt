# The objik CLI and the experiment drivers.
