// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// What a component shows for a finding or a failed binding call. The components map Level to
// GH_RuntimeMessageLevel one to one.
using System;
using System.Collections.Generic;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Core
{
    /// <summary>Mirrors GH_RuntimeMessageLevel's Remark, Warning and Error.</summary>
    internal enum Level { Remark, Warning, Error }

    internal sealed class Message
    {
        public readonly Level Level;
        public readonly string Text;

        public Message(Level level, string text)
        {
            Level = level;
            Text = text;
        }

        public override string ToString() { return Level + ": " + Text; }
    }

    /// <summary>The findings of checking a component's inputs; any Error means "do not solve".</summary>
    internal sealed class Findings
    {
        public readonly List<Message> Messages = new List<Message>();

        public bool HasErrors
        {
            get { return Messages.Exists(m => m.Level == Level.Error); }
        }

        public void Error(string text) { Messages.Add(new Message(Level.Error, text)); }
        public void Warning(string text) { Messages.Add(new Message(Level.Warning, text)); }
        public void Remark(string text) { Messages.Add(new Message(Level.Remark, text)); }
    }

    internal static class RuntimeMessages
    {
        /// <summary>The text a cancelled solve shows (a Warning, so the user sees the outputs are empty).</summary>
        public const string Cancelled = "cancelled";

        /// <summary>The runtime message for an exception thrown by a binding call: a status code
        /// becomes its native text plus the status name; cancellation a Warning "cancelled"; a
        /// springgrid bug says to report it; a library that cannot be loaded and bad arguments are
        /// Errors with their own text.</summary>
        public static Message FromException(Exception e)
        {
            if (e == null) throw new ArgumentNullException("e");
            var sg = e as SpringGridException;
            if (sg != null)
            {
                switch (sg.Status)
                {
                    case Status.Cancelled:
                        return new Message(Level.Warning, Cancelled);
                    case Status.Panic:
                        return new Message(Level.Error, "springgrid bug (" + sg.StatusName + " in " + sg.Function
                            + "), please report it with this text: " + sg.NativeMessage);
                    case Status.Failed:
                        return new Message(Level.Error, "the computation failed: " + Text(sg) + " (" + sg.StatusName + ")");
                    default:
                        return new Message(Level.Error, Text(sg) + " (" + sg.StatusName + ")");
                }
            }
            if (e is DllNotFoundException || e is InvalidOperationException)
                return new Message(Level.Error, e.Message);
            if (e is ArgumentException) return new Message(Level.Error, "invalid input: " + e.Message);
            return new Message(Level.Error, e.GetType().Name + ": " + e.Message);
        }

        /// <summary>The text of the Remark for a relaxation that stopped at its step limit when the
        /// library gave no StepLimit warning for it.</summary>
        public const string NotConverged = "The relaxation stopped at its step limit before converging; raise Max iterations";

        /// <summary>The runtime messages for what a grid result is worth a look for: each of its
        /// warnings (folded or poor cells, nodes off the surface, a missed edge length, a step
        /// limit; ABI 3) becomes a Warning with the library's message, in the library's order; a
        /// relaxation that did not converge without a StepLimit warning saying so stays a Remark.</summary>
        public static List<Message> FromResult(GridResult result)
        {
            if (result == null) throw new ArgumentNullException("result");
            var messages = new List<Message>();
            var warnings = result.Warnings ?? (IReadOnlyList<GridWarning>)new GridWarning[0];
            bool stepLimit = false;
            foreach (var w in warnings)
            {
                messages.Add(new Message(Level.Warning, w.Message));
                stepLimit |= w.Code == WarningKind.StepLimit;
            }
            if (!stepLimit && result.Report != null && !result.Report.Relaxation.Converged)
                messages.Add(new Message(Level.Remark, NotConverged));
            return messages;
        }

        private static string Text(SpringGridException e)
        {
            return string.IsNullOrEmpty(e.NativeMessage) ? e.Function + " failed" : e.NativeMessage;
        }
    }
}
