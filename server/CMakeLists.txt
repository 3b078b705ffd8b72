# daemon: see issue 5
