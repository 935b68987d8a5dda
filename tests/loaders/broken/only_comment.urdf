<!-- expect: only_comment.urdf:1: the URDF holds no XML element -->
