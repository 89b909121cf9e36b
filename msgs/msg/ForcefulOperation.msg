# One forceful operation F = (f, p) applied by the person on the object (thesis Eq. 3.1).
uint8 TYPE_CUTTING=0
uint8 TYPE_DRILLING=1
uint8 TYPE_PUNCTURING=2
uint8 TYPE_INSERTING=3
uint8 TYPE_CUSTOM=4

uint8 type
string name                  # optional label shown to the person, e.g. "hole 3"
geometry_msgs/Pose pose      # tool frame in the object frame; +z along the operation axis (the push)
bool use_default_model       # true: take the model of this type from the operation library
OperationModel model         # used when use_default_model is false (required for TYPE_CUSTOM)
