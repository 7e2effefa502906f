# BVH joint name -> rig joint name (docs/synth-body.md, "BVH name maps").
# The CMU MotionBuilder-friendly release (cgspeed 2010) already uses the rig's names:
# this map is the identity, the template for other skeletons.
name: cmu_mb
units_to_m: 0.05644444444444444  # CMU units: 0.0254 / 0.45 m
joints:
  Hips: Hips
  LHipJoint: LHipJoint
  LeftUpLeg: LeftUpLeg
  LeftLeg: LeftLeg
  LeftFoot: LeftFoot
  LeftToeBase: LeftToeBase
  RHipJoint: RHipJoint
  RightUpLeg: RightUpLeg
  RightLeg: RightLeg
  RightFoot: RightFoot
  RightToeBase: RightToeBase
  LowerBack: LowerBack
  Spine: Spine
  Spine1: Spine1
  Neck: Neck
  Neck1: Neck1
  Head: Head
  LeftShoulder: LeftShoulder
  LeftArm: LeftArm
  LeftForeArm: LeftForeArm
  LeftHand: LeftHand
  LeftFingerBase: LeftFingerBase
  LeftHandIndex1: LeftHandIndex1
  LThumb: LThumb
  RightShoulder: RightShoulder
  RightArm: RightArm
  RightForeArm: RightForeArm
  RightHand: RightHand
  RightFingerBase: RightFingerBase
  RightHandIndex1: RightHandIndex1
  RThumb: RThumb
