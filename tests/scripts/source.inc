echo inner
expect nosuch == 1
