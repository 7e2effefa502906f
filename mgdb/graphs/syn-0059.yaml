id: syn-0059
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19499675935693309, volume: 0.10390589654652391,
  height: 0.776470588235294}
- {id: 1, label: LOWBODY, length: 0.06488759539354297, volume: 0.15397375961393456,
  height: 0.6399999999999999}
- {id: 2, label: HEAD, length: 0.07759612935028808, volume: 0.1140099532498869, height: 0.9246153846153845}
- {id: 3, label: BODY, length: 0.02393860147644643, volume: 0.034685567787664, height: 0.7799999999999999}
- {id: 4, label: LEG_B, length: 0.23074727771691303, volume: 0.26647564469914037,
  height: 0.3225}
- {id: 5, label: ARM_A, length: 0.17152228102990913, volume: 0.08128487407630824,
  height: 0.8942857142857144}
- {id: 6, label: LEG_A, length: 0.2363113556759672, volume: 0.245664304026542, height: 0.26153846153846144}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
