id: syn-3479
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.10883071093024128, volume: 0.08307247772694437,
  height: 0.714859437751004}
- {id: 1, label: LOWBODY, length: 0.062236970581371294, volume: 0.06338791235251626,
  height: 0.6633807959109164}
- {id: 2, label: BODY, length: 0.02565875731529901, volume: 0.0193233806886588, height: 0.7520080321285141}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11696906866719665, volume: 0.2078015892126174,
  height: 0.8855421686746987}
- {id: 4, label: BODY_LEGS, length: 0.33000256243987586, volume: 0.3046592824464243,
  height: 0.28447121820615795}
- {id: 5, label: LEG_A, length: 0.2511211509433182, volume: 0.22411509751986516, height: 0.4566265060240963}
- {id: 6, label: ARM_A, length: 0.10518077912269788, volume: 0.09764026005297376,
  height: 0.7243090007087172}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
