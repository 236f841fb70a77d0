# placeholder; the master is being written
