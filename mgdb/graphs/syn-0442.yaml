id: syn-0442
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.09081723216523929, volume: 0.19748083242059147, height: 0.557070707070707}
- {id: 1, label: ARM_B, length: 0.2032329113013305, volume: 0.10788608981380067, height: 0.8149350649350648}
- {id: 2, label: LEG_B, length: 0.2361793692353806, volume: 0.244249726177437, height: 0.24441287878787876}
- {id: 3, label: HEAD, length: 0.07292463083571571, volume: 0.1117196056955093, height: 0.7321428571428572}
- {id: 4, label: LEG_A, length: 0.24257863837378935, volume: 0.2393209200438116, height: 0.22788935870331212}
- {id: 5, label: ARM_A, length: 0.15426721808854452, volume: 0.09934282584884994,
  height: 0.6095454545454545}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
