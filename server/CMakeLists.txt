# server: see issue 4
