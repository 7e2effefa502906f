id: syn-0563
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18218133219246177, volume: 0.10800407562549531,
  height: 0.8351012536162006}
- {id: 1, label: HEAD, length: 0.11468465277018657, volume: 0.13506170044152613, height: 0.9053651266766023}
- {id: 2, label: BODY, length: 0.06998983010385437, volume: 0.16857239895845127, height: 0.6316029143897998}
- {id: 3, label: LEG_B, length: 0.22616954058572494, volume: 0.2629910562662742, height: 0.269772792637331}
- {id: 4, label: ARM_A, length: 0.18581561358838095, volume: 0.10664553379372807,
  height: 0.8351012536162006}
- {id: 5, label: LEG_A, length: 0.22115903075939153, volume: 0.2187252349145251, height: 0.2628415300546448}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
