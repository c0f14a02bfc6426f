"""The plug-in ROMs' statements, each module registering itself with the compiler."""
