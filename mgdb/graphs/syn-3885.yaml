id: syn-3885
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1410
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1410
nodes:
- {id: 0, label: LEG_B, length: 0.24773684785316796, volume: 0.26236152391245604,
  height: 0.3248847926267281}
- {id: 1, label: LEG_A, length: 0.2526148883848559, volume: 0.2561469873007295, height: 0.3823760818253344}
- {id: 2, label: LOWBODY, length: 0.04826970648726712, volume: 0.11821129424479869,
  height: 0.7506720430107526}
- {id: 3, label: BODY, length: 0.038576352229160796, volume: 0.05768711159146176,
  height: 0.8611111111111113}
- {id: 4, label: ARM_A, length: 0.17580990069378122, volume: 0.11780599837881651,
  height: 0.7761847869374751}
- {id: 5, label: ARM_B, length: 0.164533575934673, volume: 0.07295325587679005, height: 0.8103448275862069}
- {id: 6, label: HEAD, length: 0.07245872841709404, volume: 0.11483382869494729, height: 0.956575682382134}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
