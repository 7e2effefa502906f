id: syn-0872
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026315926263838427, volume: 0.0028366279585143165,
  height: 0.48255813953488375}
- {id: 1, label: ARM_B, length: 0.13792608381550947, volume: 0.08040067369914015,
  height: 0.6267273340074146}
- {id: 2, label: UNLABELED, length: 0.017478626898214833, volume: 0.0010637354844428685,
  height: 0.502906976744186}
- {id: 3, label: BODY, length: 0.01427473576370939, volume: 0.02570694087403599, height: 0.6537467700258398}
- {id: 4, label: HEAD, length: 0.07477738420012245, volume: 0.12419111780870493, height: 0.7497231450719822}
- {id: 5, label: LOWBODY, length: 0.06774777801817725, volume: 0.17844162751529122,
  height: 0.5581395348837209}
- {id: 6, label: ARM_A, length: 0.17406300148040496, volume: 0.10504387908873328,
  height: 0.7887596899224804}
- {id: 7, label: LEG_B, length: 0.21754363558566997, volume: 0.23987235174186688,
  height: 0.2383720930232558}
- {id: 8, label: LEG_A, length: 0.225867971130925, volume: 0.2403155748603847, height: 0.23947951273532672}
- {id: 9, label: UNLABELED, length: 0.025186383247687957, volume: 0.0015069586029607305,
  height: 0.9767441860465116}
- {id: 10, label: UNLABELED, length: 0.01881847359574012, volume: 0.0006205123659250067,
  height: 0.9680232558139534}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 9]
- [6, 10]
- [7, 8]
- [9, 10]
