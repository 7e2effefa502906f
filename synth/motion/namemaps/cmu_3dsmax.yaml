# BVH joint name -> rig joint name (docs/synth-body.md, "BVH name maps").
# The CMU 3dsMax-friendly release (e.g. ../shared/motion/cmu/131_01.bvh). With the
# segments below it reproduces synth.retarget.TABLE_CMU_3DSMAX exactly.
name: cmu_3dsmax
units_to_m: 0.05644444444444444  # CMU units: 0.0254 / 0.45 m
joints:
  Hips: Hips
  LHipJoint: LHipJoint
  LeftHip: LeftUpLeg
  LeftKnee: LeftLeg
  LeftAnkle: LeftFoot
  LeftToe: LeftToeBase
  RHipJoint: RHipJoint
  RightHip: RightUpLeg
  RightKnee: RightLeg
  RightAnkle: RightFoot
  RightToe: RightToeBase
  lowerback: LowerBack
  Chest: Spine
  Chest2: Spine1
  lowerneck: Neck
  Neck: Neck1
  Head: Head
  LeftCollar: LeftShoulder
  LeftShoulder: LeftArm
  LeftElbow: LeftForeArm
  LeftWrist: LeftHand
  lhand: LeftFingerBase
  LFingers: LeftHandIndex1
  LThumb: LThumb
  RightCollar: RightShoulder
  RightShoulder: RightArm
  RightElbow: RightForeArm
  RightWrist: RightHand
  rhand: RightFingerBase
  RFingers: RightHandIndex1
  RThumb: RThumb
# rig bone -> [start, end] rig joints where this skeleton's segments differ
segments:
  LHipJoint: [Hips, LeftUpLeg]
  RHipJoint: [Hips, RightUpLeg]
  Spine1: [Spine, Spine1]
  LeftHand: [LeftHand, LeftHandIndex1]
  RightHand: [RightHand, RightHandIndex1]
  LeftFingerBase: [LeftHandIndex1, LeftHandIndex1_End]
  RightFingerBase: [RightHandIndex1, RightHandIndex1_End]
