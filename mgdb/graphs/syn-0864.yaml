id: syn-0864
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.01889908519126817, volume: 0.0009704455227172476,
  height: 0.9534883720930234}
- {id: 1, label: UNLABELED, length: 0.028543896046082085, volume: 0.0028231142479047205,
  height: 0.9767441860465115}
- {id: 2, label: ARM_A, length: 0.14863212343390314, volume: 0.11124834583149538,
  height: 0.8023255813953489}
- {id: 3, label: LEG_B, length: 0.19869039218763576, volume: 0.2320247022496692, height: 0.22739018087855298}
- {id: 4, label: HEAD, length: 0.06419795366037132, volume: 0.06493162770180858, height: 0.8107235142118864}
- {id: 5, label: LOWBODY, length: 0.0712944722762763, volume: 0.2119100132333481,
  height: 0.563468992248062}
- {id: 6, label: BODY, length: 0.06271531332281935, volume: 0.038464931627701815,
  height: 0.7387596899224806}
- {id: 7, label: HEAD, length: 0.05843791540316372, volume: 0.04490516100573446, height: 0.7386950904392764}
- {id: 8, label: LEG_A, length: 0.19821949090565236, volume: 0.22382002646669613,
  height: 0.2276670358065707}
- {id: 9, label: UNLABELED, length: 0.014852903887860673, volume: 0.005293339214821351,
  height: 0.6653746770025839}
- {id: 10, label: ARM_A, length: 0.04311860297781414, volume: 0.03581826202029114,
  height: 0.7262596899224806}
- {id: 11, label: ARM_B, length: 0.09239785070715306, volume: 0.027790030877812094,
  height: 0.8720930232558138}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 9]
- [3, 5]
- [3, 8]
- [4, 6]
- [4, 7]
- [4, 10]
- [4, 11]
- [5, 8]
- [5, 9]
- [6, 7]
- [6, 9]
- [6, 10]
- [7, 9]
- [7, 10]
- [9, 10]
- [10, 11]
