# client: see issue 4
