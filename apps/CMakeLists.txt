# apps added per issue
