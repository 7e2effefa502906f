id: syn-2599
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.20359179319426934, volume: 0.09826077323584802,
  height: 0.7467320261437911}
- {id: 1, label: HEAD, length: 0.061935667176540934, volume: 0.1036889332003988, height: 0.9113190730837789}
- {id: 2, label: LOWBODY, length: 0.081438524737867, volume: 0.19485986484989476,
  height: 0.6397058823529412}
- {id: 3, label: BODY, length: 0.02225875010292772, volume: 0.02780547247147446, height: 0.796078431372549}
- {id: 4, label: LEG_B, length: 0.22342673165160815, volume: 0.24238395923341086,
  height: 0.2647058823529412}
- {id: 5, label: ARM_A, length: 0.1531637712436478, volume: 0.07931760274731361, height: 0.9496281271129141}
- {id: 6, label: LEG_A, length: 0.254184761893139, volume: 0.2536833942616594, height: 0.2744055068836045}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
