#include "caseRecord.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "token.H"

namespace
{
    using namespace Foam;
    using Foam::wetDEM::caseChange;
    using Foam::wetDEM::appliedOnRestart;

    const std::string absent("(absent)");

    //- An entry's value as text, numbers to 15 digits (more than a case
    //  gives; 7400 and 7.4e3 are the same value)
    std::string entryText(const entry* e)
    {
        if (!e)
        {
            return absent;
        }
        if (e->isDict())
        {
            OStringStream os;
            e->dict().write(os, false);
            return "{ " + os.str() + "}";
        }
        std::string s;
        for (const token& t : e->stream())
        {
            OStringStream os;
            os.precision(15);
            if (t.isNumber())
            {
                os << t.number();
            }
            else
            {
                os << t;
            }
            s += (s.empty() ? "" : " ") + os.str();
        }
        return s;
    }

    void compare
    (
        const dictionary* was,
        const dictionary* now,
        const std::string& prefix,
        DynamicList<caseChange>& changes
    )
    {
        wordList keys(now ? now->toc() : wordList());
        if (was)
        {
            for (const word& k : was->toc())
            {
                if (!keys.found(k))
                {
                    keys.append(k);
                }
            }
        }
        for (const word& k : keys)
        {
            const entry* a = was ? was->findEntry(k, keyType::LITERAL) : nullptr;
            const entry* b = now ? now->findEntry(k, keyType::LITERAL) : nullptr;
            const std::string path(prefix.empty() ? std::string(k) : prefix + '/' + k);
            if ((!a || a->isDict()) && (!b || b->isDict()) && (a || b))
            {
                compare
                (
                    a ? &a->dict() : nullptr, b ? &b->dict() : nullptr, path, changes
                );
                continue;
            }
            const std::string ta(entryText(a)), tb(entryText(b));
            if (ta != tb)
            {
                changes.append({path, ta, tb, appliedOnRestart(path)});
            }
        }
    }
}


std::string Foam::wetDEM::caseRecord(const dictionary& demProperties)
{
    OStringStream os;
    os.precision(15);
    demProperties.write(os, false);
    return os.str();
}


bool Foam::wetDEM::appliedOnRestart(const std::string& keyword)
{
    const auto slash = keyword.find('/');
    const std::string top(keyword.substr(0, slash));
    const std::string leaf(keyword.substr(keyword.rfind('/') + 1));
    if (top == "materials")
    {
        // a contact angle enters only the bridge forces
        return leaf == "contactAngle";
    }
    if (top == "liquid")
    {
        return leaf != "waterContent" && leaf != "basis" && leaf != "liquidDensity";
    }
    if (top == "output")
    {
        // the tracer tags are given when the first gate opens
        return leaf != "tracerLayers";
    }
    return
        top != "contactModel" && top != "injections" && top != "walls"
     && top != "outlets" && top != "gates";
}


Foam::DynamicList<Foam::wetDEM::caseChange> Foam::wetDEM::compareCaseRecord
(
    const std::string& record,
    const dictionary& demProperties
)
{
    IStringStream is(record);
    const dictionary was(is);
    DynamicList<caseChange> changes;
    compare(&was, &demProperties, std::string(), changes);

    // the materials' order is the particles' material index
    if (was.isDict("materials") && demProperties.isDict("materials"))
    {
        const wordList a(was.subDict("materials").toc());
        const wordList b(demProperties.subDict("materials").toc());
        if (a != b)
        {
            OStringStream sa, sb;
            sa << a;
            sb << b;
            changes.append({"materials (their order)", sa.str(), sb.str(), false});
        }
    }
    return changes;
}
