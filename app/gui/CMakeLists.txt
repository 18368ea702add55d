# the workstation (next commit)
