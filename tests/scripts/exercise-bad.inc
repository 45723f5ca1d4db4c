# a header with mistakes, each reported at its line (exercise-errors.air)
exercise title A bad header
exercise limit pressure >= 10 bar weight 2
exercise limit bottle > 10 bar weight 2
exercise limit bottle >= 10 furlongs weight 2
exercise limit bottle >= 10 bar weight -1
exercise limit gas <= 10 ppm weight 1
exercise fault F1 misfire 12
exercise fault F-1! misfire 1
exercise fault F2 misfire 1
exercise fault F2 misfire 2
exercise time-limit soon
exercise penalty interlock lots
exercise abort gas 0 %LEL
exercise objectives many
exercise ack-within 20 s weight
