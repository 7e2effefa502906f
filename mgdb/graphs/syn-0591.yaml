id: syn-0591
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1685927445487922, volume: 0.1006814684546054, height: 0.7627397260273973}
- {id: 1, label: LOWBODY, length: 0.062128460265718444, volume: 0.11431083754671355,
  height: 0.6712328767123288}
- {id: 2, label: BODY, length: 0.03089104780617926, volume: 0.03154539459221807, height: 0.7799086757990866}
- {id: 3, label: LEG_B, length: 0.31393721539609676, volume: 0.2811606946581666, height: 0.2763023017426149}
- {id: 4, label: HEAD_UPARM, length: 0.0881750325305497, volume: 0.14783468894262475,
  height: 0.904109589041096}
- {id: 5, label: ARM_A, length: 0.09638598825624249, volume: 0.09661464058034733,
  height: 0.7223173515981736}
- {id: 6, label: LEG_A, length: 0.23988951119642116, volume: 0.22785227522532422,
  height: 0.45427935838894756}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
