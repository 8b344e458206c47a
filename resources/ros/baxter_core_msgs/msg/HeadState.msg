float32 pan
bool isTurning
bool isNodding
bool isPanEnabled
