id: syn-0187
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.37694620629013736, volume: 0.25931336742147554,
  height: 0.24607571560480143}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.25260593987688823, volume: 0.4879474068663258,
  height: 0.736842105263158}
- {id: 2, label: LEG_A, length: 0.37044785383297435, volume: 0.2527392257121987, height: 0.24966261808367068}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
