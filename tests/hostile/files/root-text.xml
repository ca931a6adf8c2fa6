sedris-light/1
