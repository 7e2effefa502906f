id: syn-3480
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_A, length: 0.2519195871928321, volume: 0.22017575538702303, height: 0.4566265060240963}
- {id: 1, label: ARM_B, length: 0.10551519996494162, volume: 0.09558203924401108,
  height: 0.7243090007087172}
- {id: 2, label: BODY_LEGS, length: 0.3273902643379851, volume: 0.30630793306849646,
  height: 0.28447121820615795}
- {id: 3, label: BODY, length: 0.025740338981682178, volume: 0.019742385939569042,
  height: 0.7520080321285141}
- {id: 4, label: LOWBODY, length: 0.06243485217432128, volume: 0.06614903093776334,
  height: 0.6633807959109164}
- {id: 5, label: HEAD_UPARM, length: 0.11734097021409923, volume: 0.2065125797520164,
  height: 0.8855421686746987}
- {id: 6, label: ARM_A, length: 0.10965878713413857, volume: 0.08553027567112075,
  height: 0.714859437751004}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
