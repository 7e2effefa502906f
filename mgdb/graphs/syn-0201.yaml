id: syn-0201
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.17188899221530485, volume: 0.09805054151624548,
  height: 0.7123287671232875}
- {id: 1, label: BODY_LEGS, length: 0.5058585859744146, volume: 0.6235379061371841,
  height: 0.3450197353146041}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.15675836807837729, volume: 0.18555956678700358,
  height: 0.882800608828006}
- {id: 3, label: ARM_A, length: 0.16549405373190318, volume: 0.09285198555956678,
  height: 0.7123287671232875}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
