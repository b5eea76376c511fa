// Writes the fuzzer's seed corpus: small files exercising every construct the tests cover.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

const std::string kHeader =
    "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('seed'),'2;1');\n"
    "FILE_NAME('s.stp','2024-01-01T00:00:00',('a'),('b'),'p','s','');\n"
    "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
const std::string kEnd = "ENDSEC;\nEND-ISO-10303-21;\n";

std::vector<std::string> seeds() {
    const std::vector<std::string> bodies = {
        "#1=CARTESIAN_POINT('',(0.,0.,0.));\n#2=DIRECTION('',(0.,0.,1.));\n"
        "#3=AXIS2_PLACEMENT_3D('',#1,#2,$);\n",
        "#1=X(0,-5,+7,9223372036854775807,-9223372036854775808,140737488355328);\n",
        "#1=X(1.,-2.5E-3,1.E+2,0.E+000,-0.,1.5e3,0.30000000000000004,1.7976931348623157E308,"
        "4.9E-324,1.E-400);\n",
        "#1=X('','it''s','a\\\\b','\\X\\E9','\\X2\\30D630EC\\X0\\','\\X2\\D83DDE00\\X0\\',"
        "'\\X4\\0001F600\\X0\\','\\S\\a','\\PE\\\\S\\a','wrapped\r\nline');\n",
        "#1=X(.T.,.F.,.U.,.MILLI.,\"0F3A\",\"2\",$,*);\n",
        "#1=X((1,2),(3,(4,(5,()))),(),((((6)))));\n",
        "#1=X(LENGTH_MEASURE(2.5),POSITIVE_LENGTH_MEASURE(LENGTH_MEASURE(1.)),LIST((1.,2.)));\n",
        "#5=(BOUNDED_CURVE()B_SPLINE_CURVE(2,(#6,#6,#6),.UNSPECIFIED.,.F.,.F.)"
        "RATIONAL_B_SPLINE_CURVE((1.,0.5,1.)));\n#6=CARTESIAN_POINT('',(0.,0.,0.));\n",
        "/*c*/#1/*c*/=/*c*/A(/*c*/1/*c*/,(2));\n#2=!USER(!T(1));\n",
        "#1=A(#2);\n#2=B(#3);\n#3=C(#1);\n#4=D(#4);\n",
        "#1=A(#99);\n#1=B();\n",
        "#1234=ADVANCED_FACE('',(#1),#2;\n#2=OK();\n",
        "#1=A(1)\n#2=B(2);\n",
        "#1=A(1,,2);\n#2=A((1,2);\n#3=A(LENGTH_MEASURE(1,2));\n#4=A(NAN);\n#5=A(1.#INF);\n",
        "#9223372036854775808=A();\n#1=B(#99999999999999999999);\n",
        "#1=A('never ends);\n",
        "#1=A(((((((((((((((((((((((((((((((((1)))))))))))))))))))))))))))))))));\n",
        "#1=A(\"0FFF\");\n#2=A(\"4F\");\n#3=A(\"0G\");\n",
        "#1=A(1.E999,99999999999999999999);\n",
    };
    std::vector<std::string> out;
    for (const std::string& b : bodies)
        out.push_back(kHeader + b + kEnd);
    out.push_back(kHeader + "#1=A();\nENDSEC;\nDATA('second',('S'));\n#2=B(#1);\n" + kEnd);
    out.push_back(kHeader + "#1=A();\nENDSEC;\nANCHOR;\n<a>=#1;\n" + kEnd + "trailing");
    out.push_back("ISO-10303-21;\nHEADER;\nFILE_NAME('n',42);\nENDSEC;\nDATA;\n#1=A();\n" + kEnd);
    out.push_back(kHeader.substr(0, 60));
    out.push_back(kHeader + "#1=A(); /* open comment\n");
    out.push_back("\x7F\x45LF garbage");
    out.push_back("");
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: step_fuzz_seeds <directory>\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    int i = 0;
    for (const std::string& s : seeds()) {
        std::ofstream(dir / ("seed_" + std::to_string(i++) + ".stp"), std::ios::binary) << s;
    }
    std::cout << "wrote " << i << " seeds to " << dir << "\n";
    return 0;
}
