# BVH joint name -> rig joint name (docs/synth-body.md, "BVH name maps").
# Mixamo characters exported as BVH (joint names "mixamorig:Hips", ...; remove the
# prefix below if your export has none). Lengths in centimetres. Mixamo has no hip
# or neck-base joints of its own: the legs start at the hips, the neck has one bone.
name: mixamo
units_to_m: 0.01
joints:
  mixamorig:Hips: Hips
  mixamorig:LeftUpLeg: LeftUpLeg
  mixamorig:LeftLeg: LeftLeg
  mixamorig:LeftFoot: LeftFoot
  mixamorig:LeftToeBase: LeftToeBase
  mixamorig:RightUpLeg: RightUpLeg
  mixamorig:RightLeg: RightLeg
  mixamorig:RightFoot: RightFoot
  mixamorig:RightToeBase: RightToeBase
  mixamorig:Spine: LowerBack
  mixamorig:Spine1: Spine
  mixamorig:Spine2: Spine1
  mixamorig:Neck: Neck1
  mixamorig:Head: Head
  mixamorig:LeftShoulder: LeftShoulder
  mixamorig:LeftArm: LeftArm
  mixamorig:LeftForeArm: LeftForeArm
  mixamorig:LeftHand: LeftHand
  mixamorig:LeftHandMiddle1: LeftHandIndex1
  mixamorig:LeftHandThumb1: LThumb
  mixamorig:RightShoulder: RightShoulder
  mixamorig:RightArm: RightArm
  mixamorig:RightForeArm: RightForeArm
  mixamorig:RightHand: RightHand
  mixamorig:RightHandMiddle1: RightHandIndex1
  mixamorig:RightHandThumb1: RThumb
segments:
  Neck: [Spine1, Neck1]
  LeftHand: [LeftHand, LeftHandIndex1]
  RightHand: [RightHand, RightHandIndex1]
  LeftFingerBase: [LeftHandIndex1, LeftHandIndex1_End]
  RightFingerBase: [RightHandIndex1, RightHandIndex1_End]
