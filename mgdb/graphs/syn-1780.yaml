id: syn-1780
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17821052018273362, volume: 0.10105243550339947,
  height: 0.8028438030560271}
- {id: 1, label: BODY, length: 0.09343997767660261, volume: 0.24979044425817268, height: 0.670937211449677}
- {id: 2, label: LEG_B, length: 0.21845361019413798, volume: 0.2162615255658005, height: 0.29651431209602946}
- {id: 3, label: HEAD, length: 0.08715445176988702, volume: 0.11437086709509173, height: 0.9009046052631577}
- {id: 4, label: ARM_A, length: 0.19085991212112646, volume: 0.10179752258545217,
  height: 0.7544567062818336}
- {id: 5, label: LEG_A, length: 0.23188152805551224, volume: 0.21672720499208345,
  height: 0.2698412698412697}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
