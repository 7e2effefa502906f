id: syn-0463
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18588402212630306, volume: 0.09433962264150943,
  height: 0.7712158808933005}
- {id: 1, label: LOWBODY, length: 0.06965834226750371, volume: 0.17185724028188223,
  height: 0.6615384615384615}
- {id: 2, label: HEAD, length: 0.06976769824041919, volume: 0.11298022277790405, height: 0.9153846153846154}
- {id: 3, label: BODY, length: 0.02332484249706395, volume: 0.04410093203000682, height: 0.8}
- {id: 4, label: ARM_A, length: 0.16070119122002652, volume: 0.08388270061377585,
  height: 0.9527851458885941}
- {id: 5, label: LEG_B, length: 0.2547606566835654, volume: 0.2451693566719709, height: 0.2806754221388367}
- {id: 6, label: LEG_A, length: 0.23590324696511825, volume: 0.24766992498295065,
  height: 0.325703564727955}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
