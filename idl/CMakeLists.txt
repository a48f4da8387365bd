# idl: see issue 4
