# 130 faults injected and cleared at rest: 260 events in the log before
# the start button, more than the 256 the log once held.
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
inject leak 1 g/s
clear all
