// The ns-3 side of --link ns3: an 802.11a adhoc network whose clock the Java run drives, one command at a
// time on stdin, answers on stdout (the protocol: docs/link.md, "ns3"). Default simulator, not the real-time
// one: time only moves when told, so the same commands give the same answers to the byte.

#include "ns3/core-module.h"
#include "ns3/mobility-module.h"
#include "ns3/network-module.h"
#include "ns3/propagation-module.h"
#include "ns3/spectrum-module.h"
#include "ns3/wifi-module.h"

#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace ns3;

namespace
{

// A local experimental EtherType (IEEE 802): the frames need no IP stack, only the LLC/SNAP header.
const uint16_t kEtherType = 0x88B5;
// The payload id travels in the frame's first bytes; shorter frames are padded to it.
const uint32_t kIdBytes = 8;

// What one node saw, reported by "stats".
struct Counters
{
    uint64_t sent = 0;        // frames that started on the air (PhyTxBegin)
    uint64_t received = 0;    // frames handed up by the MAC
    uint64_t collided = 0;    // PhyRxDrop because another frame was there (busy, switched, aborted by tx)
    uint64_t undecoded = 0;   // PhyRxDrop for failed preamble/header/payload decoding (weak signal or noise)
    uint64_t backoffs = 0;    // backoffs drawn by the DCF (BackoffTrace): deferrals and post-tx backoffs
    uint64_t backoffSlots = 0;
    uint64_t macDropped = 0;  // frames the MAC dropped before sending (queue full, lifetime)
};

std::vector<Counters> g_counters;
std::vector<SignalNoiseDbm> g_lastSniff; // the PHY's last successful reception, per node

// To tell a collision from a frame too weak to matter: the mean path loss (without fading, so no random draw
// is taken from the channel's streams), every node's mobility, and who sends from which address.
Ptr<PropagationLossModel> g_meanLoss;
std::vector<Ptr<MobilityModel>> g_mobility;
std::map<Mac48Address, uint32_t> g_nodeOf;
// ns-3's ThresholdPreambleDetectionModel detects no frame below this (its MinimumRssi, the 802.11a sensitivity).
const double kDetectDbm = -82;

std::map<std::string, std::string> g_settings = {
    {"nodes", "2"},
    {"seed", "1"},
    {"run", "1"},
    {"phy", "yans"},
    {"rate", "OfdmRate6Mbps"},
    {"txPowerDbm", "16.0206"},
    {"txGainDbi", "5"},
    {"rxGainDbi", "5"},
    {"noiseFigureDb", "7"},
    {"channel", "36"},
    {"loss", "logdistance"},
    {"lossExponent", "3"},
    {"referenceLossDb", "46.6777"},
    {"nakagamiM", "1"},
    {"delay", "constant"},
};

// The answer to the current "advance", written with one fwrite when it ends. 100 nodes in range make ~50 000
// receptions per simulated second: printf's format parsing and multi-precision float formatting were 6 % of the
// program's instructions; to_chars gives the same digits (its fixed format is defined as printf's "%.*f").
std::string g_answer;

template <typename T>
void
Put(T value)
{
    char text[24];
    g_answer.append(text, std::to_chars(text, text + sizeof text, value).ptr);
}

// As printf("%.3f"); the buffer holds any double in fixed notation (DBL_MAX has 309 integer digits).
void
PutMilli(double value)
{
    char text[320];
    g_answer.append(text, std::to_chars(text, text + sizeof text, value, std::chars_format::fixed, 3).ptr);
}

void
OnRx(uint32_t node, Ptr<NetDevice>, Ptr<const Packet> packet, uint16_t, const Address&)
{
    uint8_t id[kIdBytes];
    packet->CopyData(id, kIdBytes);
    uint64_t payloadId = 0;
    for (uint32_t i = 0; i < kIdBytes; i++)
    {
        payloadId = payloadId << 8 | id[i];
    }
    g_counters[node].received++;
    const SignalNoiseDbm& s = g_lastSniff[node];
    g_answer += "rx ";
    Put(node);
    g_answer += ' ';
    Put(payloadId);
    g_answer += ' ';
    Put(Simulator::Now().GetNanoSeconds());
    g_answer += ' ';
    PutMilli(s.signal);
    g_answer += ' ';
    PutMilli(s.signal - s.noise);
    g_answer += '\n';
}

// Fired by the PHY in the same event that hands the frame to the MAC, just before: the values of OnRx.
void
OnSniff(uint32_t node, Ptr<const Packet>, uint16_t, WifiTxVector, MpduInfo, SignalNoiseDbm signal, uint16_t)
{
    g_lastSniff[node] = signal;
}

double Number(const std::string& key);

// Whether the frame in {@code packet} (a PSDU: MAC header first) reached {@code node} strong enough to be detected
// had it been alone: only then did another frame, not the distance, cost it.
bool
Detectable(uint32_t node, Ptr<const Packet> packet)
{
    WifiMacHeader header;
    if (packet->PeekHeader(header) == 0 || g_nodeOf.count(header.GetAddr2()) == 0)
    {
        return false;
    }
    uint32_t sender = g_nodeOf[header.GetAddr2()];
    double rxDbm = g_meanLoss->CalcRxPower(Number("txPowerDbm") + Number("txGainDbi"),
                                           g_mobility[sender],
                                           g_mobility[node]) +
                   Number("rxGainDbi");
    return rxDbm >= kDetectDbm;
}

void
OnRxDrop(uint32_t node, Ptr<const Packet> packet, WifiPhyRxfailureReason reason)
{
    switch (reason)
    {
    case RXING:
    case TXING:
    case BUSY_DECODING_PREAMBLE:
    case RECEPTION_ABORTED_BY_TX:
    case PREAMBLE_DETECTION_PACKET_SWITCH:
    case FRAME_CAPTURE_PACKET_SWITCH:
        // dropped because the PHY was busy; a frame too weak to be detected counts as lost to the distance
        if (Detectable(node, packet))
        {
            g_counters[node].collided++;
        }
        else
        {
            g_counters[node].undecoded++;
        }
        break;
    default:
        g_counters[node].undecoded++;
    }
}

void
OnTxBegin(uint32_t node, Ptr<const Packet>, double)
{
    g_counters[node].sent++;
}

void
OnBackoff(uint32_t node, uint32_t slots, uint8_t)
{
    g_counters[node].backoffs++;
    g_counters[node].backoffSlots += slots;
}

void
OnMacDrop(uint32_t node, Ptr<const Packet>)
{
    g_counters[node].macDropped++;
}

[[noreturn]] void
Fail(const std::string& why)
{
    std::printf("error %s\n", why.c_str());
    std::fflush(stdout);
    std::exit(2);
}

const std::string&
Setting(const std::string& key)
{
    return g_settings.at(key);
}

double
Number(const std::string& key)
{
    const std::string& text = Setting(key);
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0')
    {
        Fail(key + ": not a number: " + text);
    }
    return v;
}

Ptr<PropagationLossModel>
MakeLoss()
{
    const std::string& loss = Setting("loss");
    Ptr<PropagationLossModel> first;
    if (loss == "logdistance" || loss == "nakagami")
    {
        Ptr<LogDistancePropagationLossModel> m = CreateObject<LogDistancePropagationLossModel>();
        m->SetAttribute("Exponent", DoubleValue(Number("lossExponent")));
        m->SetAttribute("ReferenceLoss", DoubleValue(Number("referenceLossDb")));
        first = m;
    }
    else if (loss == "friis")
    {
        first = CreateObject<FriisPropagationLossModel>();
    }
    else if (loss == "tworayground")
    {
        first = CreateObject<TwoRayGroundPropagationLossModel>();
    }
    else
    {
        Fail("loss: expected logdistance, friis, tworayground or nakagami, got " + loss);
    }
    if (loss == "friis" || loss == "tworayground")
    {
        // Both need the carrier frequency; channel 36 of 5 GHz is centred on 5180 MHz.
        double hz = (5000.0 + 5.0 * Number("channel")) * 1e6;
        first->SetAttribute("Frequency", DoubleValue(hz));
    }
    if (loss == "nakagami")
    {
        // Fading on top of the mean path loss: m = 1 is Rayleigh, larger m a steadier channel.
        Ptr<NakagamiPropagationLossModel> fading = CreateObject<NakagamiPropagationLossModel>();
        double m = Number("nakagamiM");
        fading->SetAttribute("m0", DoubleValue(m));
        fading->SetAttribute("m1", DoubleValue(m));
        fading->SetAttribute("m2", DoubleValue(m));
        first->SetNext(fading);
    }
    return first;
}

// The same path loss without the Nakagami fading: the mean received power, for telling collisions apart.
Ptr<PropagationLossModel>
MakeMeanLoss(Ptr<PropagationLossModel> loss)
{
    if (Setting("loss") != "nakagami")
    {
        return loss;
    }
    Ptr<LogDistancePropagationLossModel> m = CreateObject<LogDistancePropagationLossModel>();
    m->SetAttribute("Exponent", DoubleValue(Number("lossExponent")));
    m->SetAttribute("ReferenceLoss", DoubleValue(Number("referenceLossDb")));
    return m;
}

Ptr<PropagationDelayModel>
MakeDelay()
{
    const std::string& delay = Setting("delay");
    if (delay == "constant")
    {
        return CreateObject<ConstantSpeedPropagationDelayModel>();
    }
    if (delay == "random")
    {
        return CreateObject<RandomPropagationDelayModel>();
    }
    Fail("delay: expected constant or random, got " + delay);
}

// Applies the "init" line's key=value settings over the defaults.
void
ReadSettings(std::istringstream& words)
{
    std::string pair;
    while (words >> pair)
    {
        size_t eq = pair.find('=');
        if (eq == std::string::npos || g_settings.count(pair.substr(0, eq)) == 0)
        {
            Fail("unknown setting: " + pair);
        }
        g_settings[pair.substr(0, eq)] = pair.substr(eq + 1);
    }
}

NetDeviceContainer
Build(NodeContainer& nodes)
{
    Ptr<PropagationLossModel> loss = MakeLoss();
    g_meanLoss = MakeMeanLoss(loss);
    Ptr<PropagationDelayModel> delay = MakeDelay();

    WifiHelper wifi;
    wifi.SetStandard(WIFI_STANDARD_80211a);
    const std::string& rate = Setting("rate");
    // Broadcast frames go at the non-unicast mode, not the data mode: set both.
    wifi.SetRemoteStationManager("ns3::ConstantRateWifiManager",
                                 "DataMode", StringValue(rate),
                                 "ControlMode", StringValue(rate),
                                 "NonUnicastMode", StringValue(rate));
    WifiMacHelper mac;
    mac.SetType("ns3::AdhocWifiMac");

    std::string channel = "{" + Setting("channel") + ", 20, BAND_5GHZ, 0}";
    NetDeviceContainer devices;
    auto configure = [&](WifiPhyHelper& phy) {
        phy.Set("ChannelSettings", StringValue(channel));
        phy.Set("TxPowerStart", DoubleValue(Number("txPowerDbm")));
        phy.Set("TxPowerEnd", DoubleValue(Number("txPowerDbm")));
        phy.Set("TxGain", DoubleValue(Number("txGainDbi")));
        phy.Set("RxGain", DoubleValue(Number("rxGainDbi")));
        phy.Set("RxNoiseFigure", DoubleValue(Number("noiseFigureDb")));
        devices = wifi.Install(phy, mac, nodes);
    };
    const std::string& phyKind = Setting("phy");
    if (phyKind == "yans")
    {
        Ptr<YansWifiChannel> ch = CreateObject<YansWifiChannel>();
        ch->SetPropagationLossModel(loss);
        ch->SetPropagationDelayModel(delay);
        YansWifiPhyHelper phy;
        phy.SetChannel(ch);
        configure(phy);
    }
    else if (phyKind == "spectrum")
    {
        Ptr<MultiModelSpectrumChannel> ch = CreateObject<MultiModelSpectrumChannel>();
        ch->AddPropagationLossModel(loss);
        ch->SetPropagationDelayModel(delay);
        SpectrumWifiPhyHelper phy;
        phy.SetChannel(ch);
        configure(phy);
    }
    else
    {
        Fail("phy: expected yans or spectrum, got " + phyKind);
    }
    // Fixed stream numbers: the draws do not depend on how many objects ns-3 made before.
    int64_t stream = wifi.AssignStreams(devices, 0);
    loss->AssignStreams(stream);
    return devices;
}

void
Connect(const NetDeviceContainer& devices)
{
    for (uint32_t i = 0; i < devices.GetN(); i++)
    {
        Ptr<WifiNetDevice> dev = DynamicCast<WifiNetDevice>(devices.Get(i));
        g_nodeOf[Mac48Address::ConvertFrom(dev->GetAddress())] = i;
        g_mobility.push_back(dev->GetNode()->GetObject<MobilityModel>());
        dev->SetReceiveCallback(MakeBoundCallback(&OnRx, i));
        Ptr<WifiPhy> phy = dev->GetPhy();
        phy->TraceConnectWithoutContext("MonitorSnifferRx", MakeBoundCallback(&OnSniff, i));
        phy->TraceConnectWithoutContext("PhyRxDrop", MakeBoundCallback(&OnRxDrop, i));
        phy->TraceConnectWithoutContext("PhyTxBegin", MakeBoundCallback(&OnTxBegin, i));
        dev->GetMac()->TraceConnectWithoutContext("MacTxDrop", MakeBoundCallback(&OnMacDrop, i));
        dev->GetMac()->GetTxop()->TraceConnectWithoutContext("BackoffTrace", MakeBoundCallback(&OnBackoff, i));
    }
}

uint32_t
NodeIndex(std::istringstream& words, uint32_t count)
{
    int64_t node = -1;
    if (!(words >> node) || node < 0 || node >= count)
    {
        Fail("node index out of range");
    }
    return static_cast<uint32_t>(node);
}

void
Send(Ptr<NetDevice> dev, uint64_t payloadId, uint32_t sizeBytes)
{
    std::vector<uint8_t> bytes(std::max(sizeBytes, kIdBytes), 0);
    for (uint32_t i = 0; i < kIdBytes; i++)
    {
        bytes[i] = static_cast<uint8_t>(payloadId >> (8 * (kIdBytes - 1 - i)));
    }
    dev->Send(Create<Packet>(bytes.data(), bytes.size()), dev->GetBroadcast(), kEtherType);
}

void
PrintStats()
{
    for (uint32_t i = 0; i < g_counters.size(); i++)
    {
        const Counters& c = g_counters[i];
        std::printf("node %u sent %" PRIu64 " received %" PRIu64 " collided %" PRIu64 " undecoded %" PRIu64
                    " backoffs %" PRIu64 " backoffSlots %" PRIu64 " macDropped %" PRIu64 "\n",
                    i, c.sent, c.received, c.collided, c.undecoded, c.backoffs, c.backoffSlots, c.macDropped);
    }
}

} // namespace

int
main()
{
    std::string line;
    if (!std::getline(std::cin, line) || line.rfind("init", 0) != 0)
    {
        Fail("the first line must be: init key=value ...");
    }
    std::istringstream initWords(line.substr(4));
    ReadSettings(initWords);
    double nodesSetting = Number("nodes");
    double seed = Number("seed");
    double run = Number("run");
    if (nodesSetting < 1 || nodesSetting > 65535 || seed < 1 || seed > 4294967295.0 || run < 0)
    {
        Fail("nodes must be 1..65535, seed 1..2^32-1, run >= 0");
    }
    uint32_t count = static_cast<uint32_t>(nodesSetting);
    RngSeedManager::SetSeed(static_cast<uint32_t>(seed));
    RngSeedManager::SetRun(static_cast<uint64_t>(run));

    NodeContainer nodes;
    nodes.Create(count);
    MobilityHelper mobility;
    mobility.SetMobilityModel("ns3::ConstantPositionMobilityModel");
    mobility.Install(nodes);
    NetDeviceContainer devices = Build(nodes);
    g_counters.assign(count, Counters());
    g_lastSniff.assign(count, SignalNoiseDbm());
    Connect(devices);
    std::printf("ready %u\n", count);
    std::fflush(stdout);

    while (std::getline(std::cin, line))
    {
        std::istringstream words(line);
        std::string command;
        words >> command;
        if (command == "advance")
        {
            int64_t toNs = -1;
            words >> toNs;
            int64_t nowNs = Simulator::Now().GetNanoSeconds();
            if (toNs < nowNs)
            {
                Fail("advance: time goes backwards");
            }
            // Events at exactly toNs run too: Stop fires after the events already scheduled for its time.
            Simulator::Stop(NanoSeconds(toNs - nowNs));
            Simulator::Run();
            g_answer += "ok ";
            Put(Simulator::Now().GetNanoSeconds());
            g_answer += '\n';
            std::fwrite(g_answer.data(), 1, g_answer.size(), stdout);
            std::fflush(stdout);
            g_answer.clear();
        }
        else if (command == "pos")
        {
            uint32_t node = NodeIndex(words, count);
            double x = 0, y = 0, z = 0;
            if (!(words >> x >> y >> z))
            {
                Fail("pos: expected node x y z");
            }
            nodes.Get(node)->GetObject<MobilityModel>()->SetPosition(Vector(x, y, z));
        }
        else if (command == "tx")
        {
            uint32_t node = NodeIndex(words, count);
            int64_t size = -1;
            uint64_t payloadId = 0;
            if (!(words >> size >> payloadId) || size < 0 || size > 2304)
            {
                Fail("tx: expected node size(0..2304) payloadId");
            }
            Send(devices.Get(node), payloadId, static_cast<uint32_t>(size));
        }
        else if (command == "stats")
        {
            PrintStats();
            std::printf("ok %" PRId64 "\n", Simulator::Now().GetNanoSeconds());
            std::fflush(stdout);
        }
        else if (command == "quit")
        {
            break;
        }
        else if (!command.empty())
        {
            Fail("unknown command: " + command);
        }
    }
    Simulator::Destroy();
    return 0;
}
