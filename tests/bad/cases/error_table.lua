local a = 1
error({})
