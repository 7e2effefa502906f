id: syn-0534
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19325442865893488, volume: 0.10350640593391773,
  height: 0.5731043150397989}
- {id: 1, label: BODY, length: 0.0807342473977829, volume: 0.19150370869858394, height: 0.5203463203463202}
- {id: 2, label: HEAD, length: 0.08971464885266851, volume: 0.12306136210384357, height: 0.7329545454545454}
- {id: 3, label: LEG_B, length: 0.22931105975179122, volume: 0.2470218026522814, height: 0.213943950786056}
- {id: 4, label: ARM_A, length: 0.17580226765117007, volume: 0.10440548437851202,
  height: 0.8116883116883116}
- {id: 5, label: LEG_A, length: 0.23118334768765242, volume: 0.2305012362328613, height: 0.21381057966423814}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
