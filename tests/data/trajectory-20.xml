<?xml version="1.0" encoding="utf-8"?>
<Trajectory xmlns="http://www.energistics.org/energyml/data/witsmlv2" xmlns:eml="http://www.energistics.org/energyml/data/commonv2" uuid="7d3c2f10-7a4e-4d64-9a4e-2f0b8a9d1c11" schemaVersion="2.0">
  <eml:Citation>
    <eml:Title>205/26a-4 Plan 3 (definitive)</eml:Title>
    <eml:Originator>planning</eml:Originator>
    <eml:Creation>2026-11-02T09:00:00Z</eml:Creation>
    <eml:Format>planning export</eml:Format>
  </eml:Citation>
  <GrowingStatus>inactive</GrowingStatus>
  <MdMn uom="m" datum="RKB">0</MdMn>
  <MdMx uom="m" datum="RKB">5200</MdMx>
  <AziRef>grid north</AziRef>
  <TrajectoryStation uid="st-1">
    <TypeTrajStation>tie in point</TypeTrajStation>
    <Md uom="m" datum="RKB">0.00</Md>
    <Tvd uom="m" datum="RKB">0.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-2">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">60.00</Md>
    <Tvd uom="m" datum="RKB">60.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-3">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">120.00</Md>
    <Tvd uom="m" datum="RKB">120.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-4">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">180.00</Md>
    <Tvd uom="m" datum="RKB">180.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-5">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">240.00</Md>
    <Tvd uom="m" datum="RKB">240.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-6">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">300.00</Md>
    <Tvd uom="m" datum="RKB">300.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-7">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">360.00</Md>
    <Tvd uom="m" datum="RKB">360.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-8">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">420.00</Md>
    <Tvd uom="m" datum="RKB">420.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-9">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">480.00</Md>
    <Tvd uom="m" datum="RKB">480.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-10">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">540.00</Md>
    <Tvd uom="m" datum="RKB">540.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-11">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">600.00</Md>
    <Tvd uom="m" datum="RKB">600.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-12">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">620.00</Md>
    <Tvd uom="m" datum="RKB">620.00</Tvd>
    <Incl uom="rad">0.000000000000000</Incl>
    <Azi uom="rad">0.000000000000000</Azi>
    <DispNs uom="m">0.00</DispNs>
    <DispEw uom="m">0.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-13">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">650.00</Md>
    <Tvd uom="m" datum="RKB">649.99</Tvd>
    <Incl uom="rad">0.043633231299858</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-0.45</DispNs>
    <DispEw uom="m">-0.47</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-14">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">680.00</Md>
    <Tvd uom="m" datum="RKB">679.92</Tvd>
    <Incl uom="rad">0.087266462599716</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-1.82</DispNs>
    <DispEw uom="m">-1.88</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-15">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">710.00</Md>
    <Tvd uom="m" datum="RKB">709.74</Tvd>
    <Incl uom="rad">0.130899693899575</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-4.09</DispNs>
    <DispEw uom="m">-4.23</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-16">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">740.00</Md>
    <Tvd uom="m" datum="RKB">739.39</Tvd>
    <Incl uom="rad">0.174532925199433</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-7.26</DispNs>
    <DispEw uom="m">-7.51</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-17">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">770.00</Md>
    <Tvd uom="m" datum="RKB">768.81</Tvd>
    <Incl uom="rad">0.218166156499291</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-11.32</DispNs>
    <DispEw uom="m">-11.72</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-18">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">800.00</Md>
    <Tvd uom="m" datum="RKB">797.95</Tvd>
    <Incl uom="rad">0.261799387799149</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-16.27</DispNs>
    <DispEw uom="m">-16.85</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-19">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">830.00</Md>
    <Tvd uom="m" datum="RKB">826.75</Tvd>
    <Incl uom="rad">0.305432619099008</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-22.11</DispNs>
    <DispEw uom="m">-22.89</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-20">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">860.00</Md>
    <Tvd uom="m" datum="RKB">855.16</Tvd>
    <Incl uom="rad">0.349065850398866</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-28.80</DispNs>
    <DispEw uom="m">-29.83</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-21">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">890.00</Md>
    <Tvd uom="m" datum="RKB">883.11</Tvd>
    <Incl uom="rad">0.392699081698724</Incl>
    <Azi uom="rad">3.944444109507185</Azi>
    <DispNs uom="m">-36.36</DispNs>
    <DispEw uom="m">-37.65</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-22">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">920.00</Md>
    <Tvd uom="m" datum="RKB">910.57</Tvd>
    <Incl uom="rad">0.436332312998582</Incl>
    <Azi uom="rad">3.948807432637170</Azi>
    <DispNs uom="m">-44.73</DispNs>
    <DispEw uom="m">-46.36</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-23">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">950.00</Md>
    <Tvd uom="m" datum="RKB">937.48</Tvd>
    <Incl uom="rad">0.479965544298441</Incl>
    <Azi uom="rad">3.959803006924735</Azi>
    <DispNs uom="m">-53.85</DispNs>
    <DispEw uom="m">-55.99</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-24">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">980.00</Md>
    <Tvd uom="m" datum="RKB">963.77</Tvd>
    <Incl uom="rad">0.523598775598299</Incl>
    <Azi uom="rad">3.970624048287100</Azi>
    <DispNs uom="m">-63.65</DispNs>
    <DispEw uom="m">-66.58</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-25">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1010.00</Md>
    <Tvd uom="m" datum="RKB">989.42</Tvd>
    <Incl uom="rad">0.567232006898157</Incl>
    <Azi uom="rad">3.981445089649465</Azi>
    <DispNs uom="m">-74.10</DispNs>
    <DispEw uom="m">-78.11</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-26">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1040.00</Md>
    <Tvd uom="m" datum="RKB">1014.36</Tvd>
    <Incl uom="rad">0.610865238198015</Incl>
    <Azi uom="rad">3.992440663937029</Azi>
    <DispNs uom="m">-85.15</DispNs>
    <DispEw uom="m">-90.58</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-27">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1070.00</Md>
    <Tvd uom="m" datum="RKB">1038.55</Tvd>
    <Incl uom="rad">0.654498469497874</Incl>
    <Azi uom="rad">4.003436238224593</Azi>
    <DispNs uom="m">-96.77</DispNs>
    <DispEw uom="m">-103.99</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-28">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1100.00</Md>
    <Tvd uom="m" datum="RKB">1061.95</Tvd>
    <Incl uom="rad">0.698131700797732</Incl>
    <Azi uom="rad">4.014257279586958</Azi>
    <DispNs uom="m">-108.92</DispNs>
    <DispEw uom="m">-118.31</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-29">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1130.00</Md>
    <Tvd uom="m" datum="RKB">1084.50</Tvd>
    <Incl uom="rad">0.741764932097590</Incl>
    <Azi uom="rad">4.025078320949323</Azi>
    <DispNs uom="m">-121.55</DispNs>
    <DispEw uom="m">-133.53</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-30">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1160.00</Md>
    <Tvd uom="m" datum="RKB">1106.17</Tvd>
    <Incl uom="rad">0.785398163397448</Incl>
    <Azi uom="rad">4.036073895236887</Azi>
    <DispNs uom="m">-134.62</DispNs>
    <DispEw uom="m">-149.63</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-31">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1190.00</Md>
    <Tvd uom="m" datum="RKB">1126.92</Tvd>
    <Incl uom="rad">0.829031394697307</Incl>
    <Azi uom="rad">4.047069469524451</Azi>
    <DispNs uom="m">-148.09</DispNs>
    <DispEw uom="m">-166.61</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-32">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1220.00</Md>
    <Tvd uom="m" datum="RKB">1147.09</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-161.78</DispNs>
    <DispEw uom="m">-184.09</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-33">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1310.00</Md>
    <Tvd uom="m" datum="RKB">1207.31</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-202.95</DispNs>
    <DispEw uom="m">-236.80</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-34">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1400.00</Md>
    <Tvd uom="m" datum="RKB">1267.53</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-244.13</DispNs>
    <DispEw uom="m">-289.50</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-35">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1490.00</Md>
    <Tvd uom="m" datum="RKB">1327.75</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-285.31</DispNs>
    <DispEw uom="m">-342.21</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-36">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1580.00</Md>
    <Tvd uom="m" datum="RKB">1387.97</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-326.49</DispNs>
    <DispEw uom="m">-394.91</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-37">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1670.00</Md>
    <Tvd uom="m" datum="RKB">1448.20</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-367.66</DispNs>
    <DispEw uom="m">-447.62</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-38">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1760.00</Md>
    <Tvd uom="m" datum="RKB">1508.42</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-408.84</DispNs>
    <DispEw uom="m">-500.32</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-39">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1850.00</Md>
    <Tvd uom="m" datum="RKB">1568.64</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-450.02</DispNs>
    <DispEw uom="m">-553.03</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-40">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">1940.00</Md>
    <Tvd uom="m" datum="RKB">1628.86</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-491.19</DispNs>
    <DispEw uom="m">-605.73</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-41">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2030.00</Md>
    <Tvd uom="m" datum="RKB">1689.08</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-532.37</DispNs>
    <DispEw uom="m">-658.44</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-42">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2120.00</Md>
    <Tvd uom="m" datum="RKB">1749.30</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-573.55</DispNs>
    <DispEw uom="m">-711.14</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-43">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2210.00</Md>
    <Tvd uom="m" datum="RKB">1809.53</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-614.73</DispNs>
    <DispEw uom="m">-763.84</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-44">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2300.00</Md>
    <Tvd uom="m" datum="RKB">1869.75</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-655.90</DispNs>
    <DispEw uom="m">-816.55</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-45">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2390.00</Md>
    <Tvd uom="m" datum="RKB">1929.97</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-697.08</DispNs>
    <DispEw uom="m">-869.25</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-46">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2480.00</Md>
    <Tvd uom="m" datum="RKB">1990.19</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-738.26</DispNs>
    <DispEw uom="m">-921.96</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-47">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2570.00</Md>
    <Tvd uom="m" datum="RKB">2050.41</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-779.44</DispNs>
    <DispEw uom="m">-974.66</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-48">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2660.00</Md>
    <Tvd uom="m" datum="RKB">2110.63</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-820.61</DispNs>
    <DispEw uom="m">-1027.37</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-49">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2750.00</Md>
    <Tvd uom="m" datum="RKB">2170.86</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-861.79</DispNs>
    <DispEw uom="m">-1080.07</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-50">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2840.00</Md>
    <Tvd uom="m" datum="RKB">2231.08</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-902.97</DispNs>
    <DispEw uom="m">-1132.78</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-51">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">2930.00</Md>
    <Tvd uom="m" datum="RKB">2291.30</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-944.15</DispNs>
    <DispEw uom="m">-1185.48</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-52">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3020.00</Md>
    <Tvd uom="m" datum="RKB">2351.52</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-985.32</DispNs>
    <DispEw uom="m">-1238.19</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-53">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3110.00</Md>
    <Tvd uom="m" datum="RKB">2411.74</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1026.50</DispNs>
    <DispEw uom="m">-1290.89</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-54">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3200.00</Md>
    <Tvd uom="m" datum="RKB">2471.96</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1067.68</DispNs>
    <DispEw uom="m">-1343.59</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-55">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3290.00</Md>
    <Tvd uom="m" datum="RKB">2532.19</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1108.85</DispNs>
    <DispEw uom="m">-1396.30</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-56">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3380.00</Md>
    <Tvd uom="m" datum="RKB">2592.41</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1150.03</DispNs>
    <DispEw uom="m">-1449.00</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-57">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3470.00</Md>
    <Tvd uom="m" datum="RKB">2652.63</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1191.21</DispNs>
    <DispEw uom="m">-1501.71</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-58">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3560.00</Md>
    <Tvd uom="m" datum="RKB">2712.85</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1232.39</DispNs>
    <DispEw uom="m">-1554.41</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-59">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3650.00</Md>
    <Tvd uom="m" datum="RKB">2773.07</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1273.56</DispNs>
    <DispEw uom="m">-1607.12</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-60">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3740.00</Md>
    <Tvd uom="m" datum="RKB">2833.30</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1314.74</DispNs>
    <DispEw uom="m">-1659.82</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-61">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3830.00</Md>
    <Tvd uom="m" datum="RKB">2893.52</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1355.92</DispNs>
    <DispEw uom="m">-1712.53</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-62">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">3920.00</Md>
    <Tvd uom="m" datum="RKB">2953.74</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1397.10</DispNs>
    <DispEw uom="m">-1765.23</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-63">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4010.00</Md>
    <Tvd uom="m" datum="RKB">3013.96</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1438.27</DispNs>
    <DispEw uom="m">-1817.94</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-64">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4100.00</Md>
    <Tvd uom="m" datum="RKB">3074.18</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1479.45</DispNs>
    <DispEw uom="m">-1870.64</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-65">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4190.00</Md>
    <Tvd uom="m" datum="RKB">3134.40</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1520.63</DispNs>
    <DispEw uom="m">-1923.34</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-66">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4280.00</Md>
    <Tvd uom="m" datum="RKB">3194.63</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1561.80</DispNs>
    <DispEw uom="m">-1976.05</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-67">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4370.00</Md>
    <Tvd uom="m" datum="RKB">3254.85</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1602.98</DispNs>
    <DispEw uom="m">-2028.75</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-68">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4460.00</Md>
    <Tvd uom="m" datum="RKB">3315.07</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1644.16</DispNs>
    <DispEw uom="m">-2081.46</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-69">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4550.00</Md>
    <Tvd uom="m" datum="RKB">3375.29</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1685.34</DispNs>
    <DispEw uom="m">-2134.16</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-70">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4640.00</Md>
    <Tvd uom="m" datum="RKB">3435.51</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1726.51</DispNs>
    <DispEw uom="m">-2186.87</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-71">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4730.00</Md>
    <Tvd uom="m" datum="RKB">3495.73</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1767.69</DispNs>
    <DispEw uom="m">-2239.57</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-72">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4820.00</Md>
    <Tvd uom="m" datum="RKB">3555.96</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1808.87</DispNs>
    <DispEw uom="m">-2292.28</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-73">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">4910.00</Md>
    <Tvd uom="m" datum="RKB">3616.18</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1850.05</DispNs>
    <DispEw uom="m">-2344.98</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-74">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">5000.00</Md>
    <Tvd uom="m" datum="RKB">3676.40</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1891.22</DispNs>
    <DispEw uom="m">-2397.69</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-75">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">5090.00</Md>
    <Tvd uom="m" datum="RKB">3736.62</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1932.40</DispNs>
    <DispEw uom="m">-2450.39</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-76">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">5180.00</Md>
    <Tvd uom="m" datum="RKB">3796.84</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1973.58</DispNs>
    <DispEw uom="m">-2503.09</DispEw>
  </TrajectoryStation>
  <TrajectoryStation uid="st-77">
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Md uom="m" datum="RKB">5200.00</Md>
    <Tvd uom="m" datum="RKB">3810.23</Tvd>
    <Incl uom="rad">0.837758040957278</Incl>
    <Azi uom="rad">4.049163864626845</Azi>
    <DispNs uom="m">-1982.73</DispNs>
    <DispEw uom="m">-2514.81</DispEw>
  </TrajectoryStation>
</Trajectory>
