# tools/: command-line programs built on the libraries.
